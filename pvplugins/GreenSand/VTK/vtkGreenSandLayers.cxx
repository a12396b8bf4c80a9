#include "vtkGreenSandLayers.h"

#include "GreenSandRanks.h"
#include "vtkGreenSandRunReader.h"

#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkGreenSandLayers);

// Layer of each particle id at the reference step. Ids are usually dense (0..N-1, as the solver
// writes them), then a plain vector is used; otherwise a hash map.
struct vtkGreenSandLayers::Reference
{
  long long MinId = 0;
  std::vector<int> Dense;
  std::unordered_map<long long, int> Sparse;
  std::vector<double> Boundaries;
  double Time = 0;

  int Layer(long long id) const
  {
    if (!this->Dense.empty() || this->Sparse.empty())
    {
      const long long k = id - this->MinId;
      return (k >= 0 && k < static_cast<long long>(this->Dense.size())) ? this->Dense[k] : -1;
    }
    auto it = this->Sparse.find(id);
    return it == this->Sparse.end() ? -1 : it->second;
  }
};

namespace
{
// Visit the point sets with points of a data object (itself, or the leaves of a composite).
template <class F>
void ForEachPointSet(vtkDataObject* data, F f)
{
  if (auto* ps = vtkPointSet::SafeDownCast(data))
  {
    f(ps);
    return;
  }
  if (auto* cds = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(cds->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
    {
      if (auto* ps = vtkPointSet::SafeDownCast(it->GetCurrentDataObject()))
      {
        f(ps);
      }
    }
  }
}

// Ids of a point set: the id array as 64-bit integers, or the point index.
void ReadIds(vtkPointSet* ps, const char* name, std::vector<long long>& ids)
{
  const vtkIdType n = ps->GetNumberOfPoints();
  ids.resize(static_cast<size_t>(n));
  vtkDataArray* a = name ? ps->GetPointData()->GetArray(name) : nullptr;
  for (vtkIdType i = 0; i < n; ++i)
  {
    ids[i] = a ? static_cast<long long>(a->GetComponent(i, 0)) : static_cast<long long>(i);
  }
}

// Whether a leaf is a particle set (has the id array, or there is no id array anywhere and it
// has vertices only): walls in a run's multiblock have no id.
bool IsParticles(vtkPointSet* ps, const char* idName)
{
  return ps->GetNumberOfPoints() > 0 && idName && ps->GetPointData()->GetArray(idName);
}
}

vtkGreenSandLayers::vtkGreenSandLayers()
{
  this->SetIdArrayName("id");
}

vtkGreenSandLayers::~vtkGreenSandLayers()
{
  this->SetIdArrayName(nullptr);
}

void vtkGreenSandLayers::LayerColour(int layer, unsigned char rgb[3])
{
  // Bottom to top: blue, green, yellow, orange, red (colour-blind-safe ordering of hue).
  static const unsigned char palette[5][3] = {
    { 44, 123, 182 }, { 77, 175, 74 }, { 255, 217, 47 }, { 253, 141, 60 }, { 215, 25, 28 }
  };
  if (layer < 0)
  {
    rgb[0] = rgb[1] = rgb[2] = 128; // not yet in a layer: grey
    return;
  }
  const unsigned char* c = palette[layer % 5];
  std::copy(c, c + 3, rgb);
}

int vtkGreenSandLayers::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

int vtkGreenSandLayers::RequestInformation(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // Something upstream changed (new file, new data): the cached reference is stale.
  this->Ref.reset();
  return this->Superclass::RequestInformation(request, inputVector, outputVector);
}

double vtkGreenSandLayers::FillEndUpstream()
{
  // The run reader's information, up the first inputs (ParaView puts a filter of its own after
  // each output of a reader, which does not pass the key on).
  vtkAlgorithm* a = this;
  for (int depth = 0; depth < 16 && a && a->GetNumberOfInputPorts() > 0 &&
       a->GetNumberOfInputConnections(0) > 0;
       ++depth)
  {
    vtkInformation* info = a->GetInputInformation(0, 0);
    if (info && info->Has(vtkGreenSandRunReader::FILL_END_TIME()))
    {
      return info->Get(vtkGreenSandRunReader::FILL_END_TIME());
    }
    a = a->GetInputAlgorithm(0, 0);
  }
  return std::nan("");
}

int vtkGreenSandLayers::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (this->Ref && this->RefBuiltAt < this->GetMTime())
  {
    this->Ref.reset(); // a property changed
  }
  const int nt = inInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  if (!this->Ref && nt > 0)
  {
    // First pass: ask for the reference step.
    const double* steps = inInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    int k = this->ReferenceTimeIndex < 0 ? nt + this->ReferenceTimeIndex : this->ReferenceTimeIndex;
    const double end = this->ReferenceAtFillEnd ? this->FillEndUpstream() : std::nan("");
    if (!std::isnan(end))
    {
      // The first output at or after the fill's end.
      const double eps = 1e-9 * std::max(1.0, std::fabs(end)); // the files' digits
      k = static_cast<int>(std::lower_bound(steps, steps + nt, end - eps) - steps);
    }
    k = std::min(std::max(k, 0), nt - 1);
    this->ReferencePass = true;
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), steps[k]);
    return 1;
  }
  this->ReferencePass = false;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(),
      outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()));
  }
  else
  {
    inInfo->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  return 1;
}

int vtkGreenSandLayers::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkDataObject* output = vtkDataObject::GetData(outputVector);
  const char* idName = this->IdArrayName;

  // Are there ids at all (on any rank)? Without them every point set is taken as particles by
  // index.
  const greensand::Ranks ranks;
  bool anyIds = false;
  ForEachPointSet(input, [&](vtkPointSet* ps) { anyIds = anyIds || IsParticles(ps, idName); });
  anyIds = ranks.Any(anyIds);
  auto isParticles = [&](vtkPointSet* ps) {
    return anyIds ? IsParticles(ps, idName) : ps->GetNumberOfPoints() > 0;
  };
  const char* useIds = anyIds ? idName : nullptr;

  if (!this->Ref)
  {
    // Build the reference from this input (the reference step, or data without time).
    auto ref = std::make_unique<Reference>();
    std::vector<long long> allIds, ids;
    std::vector<double> z;
    ForEachPointSet(input, [&](vtkPointSet* ps) {
      if (!isParticles(ps))
      {
        return;
      }
      ReadIds(ps, useIds, ids);
      allIds.insert(allIds.end(), ids.begin(), ids.end());
      vtkDataArray* pts = ps->GetPoints()->GetData();
      for (vtkIdType i = 0, n = ps->GetNumberOfPoints(); i < n; ++i)
      {
        z.push_back(pts->GetComponent(i, 2));
      }
    });
    // On ranks the layers are those of the whole bed, and an element may be on another rank at
    // the time shown than at the reference: every rank keeps every id's layer.
    if (ranks.Count() > 1)
    {
      allIds = ranks.Gather(allIds);
      z = ranks.Gather(z);
    }
    const size_t n = z.size();
    const int nl = this->NumberOfLayers;
    ref->Boundaries.assign(nl + 1, 0.0);
    std::vector<int> layer(n, 0);
    if (n > 0)
    {
      const auto mm = std::minmax_element(z.begin(), z.end());
      const double zlo = *mm.first, zhi = *mm.second;
      if (this->LayerMode == EQUAL_HEIGHT)
      {
        const double h = (zhi - zlo) / nl;
        for (int k = 0; k <= nl; ++k)
        {
          ref->Boundaries[k] = zlo + k * h;
        }
        for (size_t i = 0; i < n; ++i)
        {
          const int k = h > 0 ? static_cast<int>((z[i] - zlo) / h) : 0;
          layer[i] = std::min(std::max(k, 0), nl - 1);
        }
      }
      else
      {
        // Equal counts: rank the particles by height (ties by id, so the split is stable).
        std::vector<size_t> order(n);
        for (size_t i = 0; i < n; ++i)
        {
          order[i] = i;
        }
        std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
          return z[a] < z[b] || (z[a] == z[b] && allIds[a] < allIds[b]);
        });
        for (size_t rank = 0; rank < n; ++rank)
        {
          layer[order[rank]] = static_cast<int>(rank * nl / n);
        }
        ref->Boundaries[0] = zlo;
        for (int k = 1; k < nl; ++k)
        {
          ref->Boundaries[k] = z[order[static_cast<size_t>(k) * n / nl]];
        }
        ref->Boundaries[nl] = zhi;
      }
      const auto idmm = std::minmax_element(allIds.begin(), allIds.end());
      const long long span = *idmm.second - *idmm.first + 1;
      if (span <= 4 * static_cast<long long>(n) + 16)
      {
        ref->MinId = *idmm.first;
        ref->Dense.assign(static_cast<size_t>(span), -1);
        for (size_t i = 0; i < n; ++i)
        {
          ref->Dense[allIds[i] - ref->MinId] = layer[i];
        }
      }
      else
      {
        for (size_t i = 0; i < n; ++i)
        {
          ref->Sparse[allIds[i]] = layer[i];
        }
      }
    }
    ref->Time = input->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP())
      ? input->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP())
      : 0.0;
    this->Ref = std::move(ref);
    this->RefBuiltAt = this->GetMTime();
    if (this->ReferencePass)
    {
      // Run again for the time the user asked for (RequestUpdateExtent now passes it on).
      request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
      return 1;
    }
  }
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  this->ReferencePass = false;

  output->ShallowCopy(input);
  std::vector<vtkPointSet*> in, out;
  ForEachPointSet(input, [&](vtkPointSet* ps) { in.push_back(ps); });
  ForEachPointSet(output, [&](vtkPointSet* ps) { out.push_back(ps); });
  std::vector<long long> ids;
  for (size_t b = 0; b < in.size() && b < out.size(); ++b)
  {
    if (!isParticles(in[b]))
    {
      continue;
    }
    // The shallow copy shares the arrays but has its own vtkPointData: adding is safe.
    vtkPointSet* ps = out[b];
    ReadIds(in[b], useIds, ids);
    const vtkIdType n = static_cast<vtkIdType>(ids.size());
    vtkNew<vtkIntArray> layer;
    layer->SetName("layer");
    layer->SetNumberOfTuples(n);
    vtkNew<vtkUnsignedCharArray> colour;
    colour->SetName("layer_colour");
    colour->SetNumberOfComponents(3);
    colour->SetNumberOfTuples(n);
    unsigned char* rgb = colour->GetPointer(0);
    for (vtkIdType i = 0; i < n; ++i)
    {
      const int k = this->Ref->Layer(ids[i]);
      layer->SetValue(i, k);
      LayerColour(k, rgb + 3 * i);
    }
    ps->GetPointData()->AddArray(layer);
    ps->GetPointData()->AddArray(colour);
    ps->GetPointData()->SetActiveScalars("layer");

    vtkNew<vtkFieldData> fd;
    if (in[b]->GetFieldData())
    {
      fd->ShallowCopy(in[b]->GetFieldData());
    }
    vtkNew<vtkDoubleArray> bounds;
    bounds->SetName("layer_boundaries_z_m");
    for (double v : this->Ref->Boundaries)
    {
      bounds->InsertNextValue(v);
    }
    fd->AddArray(bounds);
    vtkNew<vtkDoubleArray> rt;
    rt->SetName("layer_reference_time");
    rt->InsertNextValue(this->Ref->Time);
    fd->AddArray(rt);
    ps->SetFieldData(fd);
  }
  return 1;
}

void vtkGreenSandLayers::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfLayers: " << this->NumberOfLayers << "\n";
  os << indent << "LayerMode: " << this->LayerMode << "\n";
  os << indent << "ReferenceTimeIndex: " << this->ReferenceTimeIndex << "\n";
  os << indent << "ReferenceAtFillEnd: " << this->ReferenceAtFillEnd << "\n";
  os << indent << "IdArrayName: " << (this->IdArrayName ? this->IdArrayName : "(none)") << "\n";
}
