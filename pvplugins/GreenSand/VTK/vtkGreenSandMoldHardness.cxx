#include "vtkGreenSandMoldHardness.h"

#include "GreenSandRanks.h"
#include "GreenSandUtilities.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkGreenSandMoldHardness);

vtkGreenSandMoldHardness::vtkGreenSandMoldHardness()
{
  this->SetNumberOfInputPorts(2);
  this->SetRadiusArrayName("radius");
}

vtkGreenSandMoldHardness::~vtkGreenSandMoldHardness()
{
  this->SetRadiusArrayName(nullptr);
}

void vtkGreenSandMoldHardness::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RadiusArrayName: " << (this->RadiusArrayName ? this->RadiusArrayName : "") << "\n";
  os << indent << "LayerThickness: " << this->LayerThickness << "\n";
  os << indent << "SampleSpacing: " << this->SampleSpacing << "\n";
  os << indent << "Wall: " << this->Wall << "\n";
  os << indent << "AveragingRadius: " << this->AveragingRadius << "\n";
  os << indent << "GrainDensity: " << this->GrainDensity << "\n";
}

int vtkGreenSandMoldHardness::FillInputPortInformation(int port, vtkInformation* info)
{
  // Port 0: the particles, or a run's multiblock (its particles and walls are found in it).
  // Port 1: the surface; absent: the walls in the input.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

namespace
{
using Vec = std::array<double, 3>;
Vec Sub(const Vec& a, const Vec& b) { return { a[0] - b[0], a[1] - b[1], a[2] - b[2] }; }
Vec Cross(const Vec& a, const Vec& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
double Norm(const Vec& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

// Each measured cell's value, the area-weighted mean over the measured cells whose centres are
// within `radius` and whose normals are within 45 degrees of its own.
std::vector<double> AreaAveraged(const std::vector<double>& value, const std::vector<double>& area,
  const std::vector<Vec>& centre, const std::vector<Vec>& facing, double radius)
{
  const vtkIdType cells = static_cast<vtkIdType>(value.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(cells);
  for (vtkIdType c = 0; c < cells; ++c)
  {
    points->SetPoint(c, centre[c].data());
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(cloud);
  locator->BuildLocator();
  std::vector<double> out(value.size(), std::numeric_limits<double>::quiet_NaN());
#pragma omp parallel
  {
    vtkNew<vtkIdList> near;
#pragma omp for schedule(dynamic, 64)
    for (vtkIdType c = 0; c < cells; ++c)
    {
      if (std::isnan(value[c]))
      {
        continue;
      }
      locator->FindPointsWithinRadius(radius, centre[c].data(), near);
      double sum = 0, weight = 0;
      for (vtkIdType k = 0; k < near->GetNumberOfIds(); ++k)
      {
        const vtkIdType o = near->GetId(k);
        const Vec& f = facing[o];
        const double same = f[0] * facing[c][0] + f[1] * facing[c][1] + f[2] * facing[c][2];
        if (!std::isnan(value[o]) && same > 0.7071)
        {
          sum += area[o] * value[o];
          weight += area[o];
        }
      }
      out[c] = weight > 0 ? sum / weight : value[c];
    }
  }
  return out;
}
}

int vtkGreenSandMoldHardness::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0]);
  vtkDataObject* surfaceInput =
    inputVector[1]->GetNumberOfInformationObjects() ? vtkDataObject::GetData(inputVector[1]) : nullptr;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  // On ranks each holds its piece of the bed and the run reader gives the walls to the first:
  // every rank's particles are gathered where the surface is.
  const greensand::Ranks ranks;
  vtkPolyData* particles = greensand::FindParticles(input, this->RadiusArrayName);
  if (!ranks.Any(particles != nullptr))
  {
    vtkErrorMacro("No particles with a point-data array '"
      << (this->RadiusArrayName ? this->RadiusArrayName : "") << "' in the input.");
    return 0;
  }
  vtkPolyData* surface = vtkPolyData::SafeDownCast(surfaceInput);
  if (!surface)
  {
    surface = greensand::FindWallSurface(surfaceInput ? surfaceInput : input);
  }
  surface = surface && surface->GetNumberOfCells() > 0 ? surface : nullptr;
  if (!ranks.Any(surface != nullptr))
  {
    vtkErrorMacro("No surface: connect one to the Surface input, or give a run with its walls.");
    return 0;
  }

  std::vector<double> x, r;
  if (particles)
  {
    greensand::FlattenPoints(particles, x);
    greensand::FlattenRadius(particles, this->RadiusArrayName, r);
    x.resize(3 * r.size());
  }
  vtkSmartPointer<vtkPolyData> searched = particles;
  if (ranks.Count() > 1)
  {
    x = ranks.Gather(x);
    r = ranks.Gather(r);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(r.size()));
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(r.size()); ++i)
    {
      points->SetPoint(i, &x[3 * i]);
    }
    searched = vtkSmartPointer<vtkPolyData>::New();
    searched->SetPoints(points);
  }
  if (!surface)
  {
    return 1; // another rank's piece holds the surface
  }
  output->ShallowCopy(surface);
  const vtkIdType n = static_cast<vtkIdType>(r.size());
  const double rmax = n ? *std::max_element(r.begin(), r.end()) : 0.0;
  vtkNew<vtkStaticPointLocator> locator;
  if (n > 0)
  {
    locator->SetDataSet(searched);
    locator->SetNumberOfPointsPerBucket(4);
    locator->BuildLocator();
  }

  const double t = this->LayerThickness;
  const double h = this->SampleSpacing > 0 ? this->SampleSpacing : t / 12;
  const int depthSamples = std::max(1, static_cast<int>(std::ceil(t / h - 1e-9)));
  vtkDataArray* wall = surface->GetCellData()->GetArray("wall");
  const vtkIdType cells = surface->GetNumberOfCells();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> solid(static_cast<size_t>(cells), nan);
  std::vector<double> area(static_cast<size_t>(cells), 0.0);       // m^2
  std::vector<Vec> centre(static_cast<size_t>(cells)), facing(static_cast<size_t>(cells));
  // The cells' corners, read once (a polydata's cell access is not for many threads at once).
  std::vector<vtkIdType> start(static_cast<size_t>(cells) + 1, 0), corners;
  {
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < cells; ++c)
    {
      surface->GetCellPoints(c, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        corners.push_back(ids->GetId(k));
      }
      start[c + 1] = static_cast<vtkIdType>(corners.size());
    }
  }

#pragma omp parallel
  {
    vtkNew<vtkIdList> near;
    // Whether a point is inside a sphere.
    const auto inSand = [&](const Vec& p)
    {
      locator->FindPointsWithinRadius(rmax, p.data(), near);
      for (vtkIdType k = 0; k < near->GetNumberOfIds(); ++k)
      {
        const vtkIdType i = near->GetId(k);
        const double dx = p[0] - x[3 * i], dy = p[1] - x[3 * i + 1], dz = p[2] - x[3 * i + 2];
        if (dx * dx + dy * dy + dz * dz < r[i] * r[i])
        {
          return true;
        }
      }
      return false;
    };
#pragma omp for schedule(dynamic, 16)
    for (vtkIdType c = 0; c < cells; ++c)
    {
      if (n == 0 || (this->Wall >= 0 && (!wall || static_cast<int>(wall->GetTuple1(c)) != this->Wall)))
      {
        continue;
      }
      // The cell as triangles; each sampled by the centroids of its m x m equal sub-triangles,
      // at depthSamples heights through the layer, on both sides.
      const vtkIdType* corner = corners.data() + start[c];
      const vtkIdType nv = start[c + 1] - start[c];
      double inside[2] = { 0, 0 }, samples = 0;
      Vec weighted = { 0, 0, 0 }, normalSum = { 0, 0, 0 };
      for (vtkIdType k = 1; k + 1 < nv; ++k)  // a fan: the walls' polygons are convex
      {
        Vec a, b, d;
        surface->GetPoint(corner[0], a.data());
        surface->GetPoint(corner[k], b.data());
        surface->GetPoint(corner[k + 1], d.data());
        const Vec ab = Sub(b, a), ad = Sub(d, a);
        Vec normal = Cross(ab, ad);
        const double twiceArea = Norm(normal);
        if (!(twiceArea > 0))
        {
          continue;
        }
        for (double& v : normal)
        {
          v /= twiceArea;
        }
        const double longest = std::max({ Norm(ab), Norm(ad), Norm(Sub(d, b)) });
        const int m = std::max(1, static_cast<int>(std::ceil(longest / h - 1e-9)));
        // Each sample stands for an equal share of the triangle's area: weight by the area.
        const double weight = 0.5 * twiceArea / (static_cast<double>(m) * m);
        area[c] += 0.5 * twiceArea;
        for (int e = 0; e < 3; ++e)
        {
          weighted[e] += 0.5 * twiceArea * (a[e] + b[e] + d[e]) / 3;
          normalSum[e] += 0.5 * twiceArea * normal[e];
        }
        const auto sample = [&](double u, double v)
        {
          Vec q;
          for (int e = 0; e < 3; ++e)
          {
            q[e] = a[e] + u * ab[e] + v * ad[e];
          }
          for (int s = 0; s < 2; ++s)
          {
            const double side = s == 0 ? 1.0 : -1.0;
            for (int z = 0; z < depthSamples; ++z)
            {
              const double off = side * t * (z + 0.5) / depthSamples;
              const Vec p = { q[0] + off * normal[0], q[1] + off * normal[1], q[2] + off * normal[2] };
              inside[s] += weight * inSand(p);
            }
          }
          samples += weight * depthSamples;
        };
        for (int i = 0; i < m; ++i)
        {
          for (int j = 0; i + j < m; ++j)
          {
            sample((i + 1.0 / 3) / m, (j + 1.0 / 3) / m);
            if (i + j < m - 1)
            {
              sample((i + 2.0 / 3) / m, (j + 2.0 / 3) / m);
            }
          }
        }
      }
      if (samples > 0)
      {
        solid[c] = std::max(inside[0], inside[1]) / samples;
        const double len = Norm(normalSum);
        for (int e = 0; e < 3; ++e)
        {
          centre[c][e] = weighted[e] / area[c];
          facing[c][e] = normalSum[e] / len;
        }
      }
    }
  }
  if (this->AveragingRadius > 0)
  {
    solid = AreaAveraged(solid, area, centre, facing, this->AveragingRadius);
  }

  vtkNew<vtkDoubleArray> solidArray, voidArray, density;
  solidArray->SetName("solid_fraction");
  voidArray->SetName("void_fraction");
  density->SetName("bulk_density_kg_per_m3");
  for (vtkDoubleArray* a : { solidArray.GetPointer(), voidArray.GetPointer(), density.GetPointer() })
  {
    a->SetNumberOfTuples(cells);
  }
  for (vtkIdType c = 0; c < cells; ++c)
  {
    solidArray->SetValue(c, solid[c]);
    voidArray->SetValue(c, 1 - solid[c]);
    density->SetValue(c, solid[c] * this->GrainDensity);
  }
  output->GetCellData()->AddArray(solidArray);
  output->GetCellData()->AddArray(voidArray);
  if (this->GrainDensity > 0)
  {
    output->GetCellData()->AddArray(density);
  }
  output->GetCellData()->SetActiveScalars("solid_fraction");
  vtkNew<vtkDoubleArray> thickness;
  thickness->SetName("layer_thickness_m");
  thickness->InsertNextValue(t);
  output->GetFieldData()->AddArray(thickness);
  return 1;
}
