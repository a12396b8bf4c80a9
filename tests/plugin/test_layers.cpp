// Layer Colouring through VTK alone: equal counts at the reference step, the layer kept by id
// while the bed is squeezed and the points are reordered, equal-height layers.
#include "packings.h"

#include <vtkGreenSandLayers.h>

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPolyDataAlgorithm.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>

namespace
{
// A bed of N random spheres squeezed over time: z scaled by (1 - 0.4 t), and the particles
// written in a different order at every step, as a solver that re-sorts them would.
class SqueezeSource : public vtkPolyDataAlgorithm
{
public:
  static SqueezeSource* New();
  vtkTypeMacro(SqueezeSource, vtkPolyDataAlgorithm);
  int Executions = 0;
  std::vector<double> Requested;

protected:
  SqueezeSource() { this->SetNumberOfInputPorts(0); }
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    const double t[4] = { 0.0, 0.5, 1.0, 1.5 };
    out->GetInformationObject(0)->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), t, 4);
    const double range[2] = { 0.0, 1.5 };
    out->GetInformationObject(0)->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
    return 1;
  }
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out) override
  {
    vtkInformation* info = out->GetInformationObject(0);
    const double t = info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
      ? info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
      : 0.0;
    ++this->Executions;
    this->Requested.push_back(t);
    const int n = 1000;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 0.05);
    std::vector<std::array<double, 3>> c(n);
    for (auto& p : c)
    {
      p = { u(rng) - 0.025, u(rng) - 0.025, 2 * u(rng) };
    }
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::mt19937 shuffle(static_cast<unsigned>(1000 * t) + 1);
    std::shuffle(order.begin(), order.end(), shuffle);
    std::vector<std::array<double, 3>> cs(n);
    for (int k = 0; k < n; ++k)
    {
      cs[k] = c[order[k]];
      cs[k][2] *= 1.0 - 0.4 * t;
    }
    auto pd = packings::Make(cs, std::vector<double>(n, 1e-3));
    auto* id = pd->GetPointData()->GetArray("id");
    for (int k = 0; k < n; ++k)
    {
      id->SetComponent(k, 0, order[k]);
    }
    vtkPolyData::GetData(out)->ShallowCopy(pd);
    vtkPolyData::GetData(out)->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
    return 1;
  }
};
vtkStandardNewMacro(SqueezeSource);

std::map<long long, int> LayerById(vtkPolyData* pd)
{
  std::map<long long, int> m;
  auto* id = pd->GetPointData()->GetArray("id");
  auto* layer = pd->GetPointData()->GetArray("layer");
  REQUIRE(layer != nullptr);
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    m[static_cast<long long>(id->GetComponent(i, 0))] = static_cast<int>(layer->GetComponent(i, 0));
  }
  return m;
}
}

TEST_CASE("five equal-count layers, kept by id through the squeeze", "[plugin][layers]")
{
  vtkNew<SqueezeSource> src;
  vtkNew<vtkGreenSandLayers> f;
  f->SetInputConnection(src->GetOutputPort());
  f->UpdateTimeStep(1.5); // the filter must fetch t = 0 (the reference) by itself
  REQUIRE(std::find(src->Requested.begin(), src->Requested.end(), 0.0) != src->Requested.end());
  const auto late = LayerById(vtkPolyData::SafeDownCast(f->GetOutputDataObject(0)));
  f->UpdateTimeStep(0.0);
  auto* ref = vtkPolyData::SafeDownCast(f->GetOutputDataObject(0));
  const auto early = LayerById(ref);
  CHECK(late == early);

  // Equal counts, ordered bottom (0) to top (4) by the reference heights.
  std::map<int, int> count;
  std::map<int, std::pair<double, double>> span;
  auto* layer = ref->GetPointData()->GetArray("layer");
  for (vtkIdType i = 0; i < ref->GetNumberOfPoints(); ++i)
  {
    const int k = static_cast<int>(layer->GetComponent(i, 0));
    const double z = ref->GetPoint(i)[2];
    if (!count[k]++)
    {
      span[k] = { z, z };
    }
    span[k].first = std::min(span[k].first, z);
    span[k].second = std::max(span[k].second, z);
  }
  REQUIRE(count.size() == 5);
  for (int k = 0; k < 5; ++k)
  {
    CHECK(count[k] == 200);
    if (k > 0)
    {
      CHECK(span[k].first >= span[k - 1].second);
    }
  }
  auto* colour = ref->GetPointData()->GetArray("layer_colour");
  REQUIRE(colour != nullptr);
  CHECK(colour->GetNumberOfComponents() == 3);
  CHECK(ref->GetFieldData()->GetArray("layer_boundaries_z_m")->GetNumberOfTuples() == 6);

  // A later time again: still the same layers, and no second reference pass is needed.
  const int before = src->Executions;
  f->UpdateTimeStep(1.0);
  CHECK(src->Executions == before + 1);
  CHECK(LayerById(vtkPolyData::SafeDownCast(f->GetOutputDataObject(0))) == early);
}

TEST_CASE("equal-height layers and a reference step at the end", "[plugin][layers]")
{
  vtkNew<SqueezeSource> src;
  vtkNew<vtkGreenSandLayers> f;
  f->SetInputConnection(src->GetOutputPort());
  f->SetLayerMode(vtkGreenSandLayers::EQUAL_HEIGHT);
  f->SetNumberOfLayers(4);
  f->SetReferenceTimeIndex(-1); // t = 1.5
  f->UpdateTimeStep(0.0);
  auto* b = vtkPolyData::SafeDownCast(f->GetOutputDataObject(0))->GetFieldData()->GetArray("layer_boundaries_z_m");
  REQUIRE(b->GetNumberOfTuples() == 5);
  const double h = b->GetComponent(1, 0) - b->GetComponent(0, 0);
  for (int k = 1; k < 4; ++k)
  {
    CHECK(b->GetComponent(k + 1, 0) - b->GetComponent(k, 0) == Approx(h));
  }
  CHECK(vtkPolyData::SafeDownCast(f->GetOutputDataObject(0))->GetFieldData()->GetArray("layer_reference_time")->GetComponent(0, 0) == 1.5);
  // At t = 0 the bed is taller (z / 0.4): heights in the upper layers reach above the top boundary.
  double zmax = 0;
  for (vtkIdType i = 0; i < vtkPolyData::SafeDownCast(f->GetOutputDataObject(0))->GetNumberOfPoints(); ++i)
  {
    zmax = std::max(zmax, vtkPolyData::SafeDownCast(f->GetOutputDataObject(0))->GetPoint(i)[2]);
  }
  CHECK(zmax > b->GetComponent(4, 0));
}
