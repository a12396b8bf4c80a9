#include "vtkGreenSandMoldHardness.h"

#include "GreenSandRanks.h"
#include "GreenSandUtilities.h"

#include "vtkCellArray.h"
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
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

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
  os << indent << "CellSize: " << this->CellSize << "\n";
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

// Points of a triangle that stand for equal shares of its area: N = 4 area / h^2 of them (at
// least one), whatever its shape, spread evenly over it by a low-discrepancy sequence, Roberts'
// R2 (M. Roberts, "The unreasonable effectiveness of quasirandom sequences", 2018: the k-th point
// of the unit square is frac(1/2 + k (1/g, 1/g^2)), g the plastic number), folded into the
// triangle. A long thin strip of a flask's side costs what its area does, and is sampled all
// along its length; a regular grid (m x m sub-triangles) would cost (length / h)^2 with m from its
// longest edge, or leave a strip's length coarse with m from its area, and alias with a lattice.
// The points do not depend on the triangle's winding (b and c are taken in a fixed order): a
// surface turned over is sampled at the same points.
void TriangleSamples(const Vec& a, const Vec& b0, const Vec& c0, double h, std::vector<Vec>& out)
{
  out.clear();
  const bool swap = c0 < b0; // std::array's lexicographic order
  const Vec& b = swap ? c0 : b0;
  const Vec& c = swap ? b0 : c0;
  const Vec ab = Sub(b, a), ac = Sub(c, a);
  const double area = 0.5 * Norm(Cross(ab, ac));
  const long long n = std::max(1LL, static_cast<long long>(std::ceil(4 * area / (h * h) - 1e-9)));
  const double g = 1.32471795724474602596; // x^3 = x + 1
  const double step[2] = { 1 / g, 1 / (g * g) };
  for (long long k = 0; k < n; ++k)
  {
    double u = 0.5 + step[0] * static_cast<double>(k), v = 0.5 + step[1] * static_cast<double>(k);
    u -= std::floor(u);
    v -= std::floor(v);
    if (u + v > 1) // the square's other half, folded onto the triangle
    {
      u = 1 - u;
      v = 1 - v;
    }
    out.push_back({ a[0] + u * ab[0] + v * ac[0], a[1] + u * ab[1] + v * ac[1], a[2] + u * ab[2] + v * ac[2] });
  }
}

// The surface as triangles no longer than `size` along any edge: each cell fanned into triangles,
// and each triangle cut at the middle of its longest edge until it is short enough (an edge's
// middle made once for the triangles on either side of it). A cell keeps its cell data in its
// pieces. A flask's side, a few strips as tall as the flask, is then painted by height, not by a
// mean over the sand and the empty flask above it.
vtkSmartPointer<vtkPolyData> Refined(vtkPolyData* surface, double size)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->DeepCopy(surface->GetPoints());
  vtkNew<vtkCellArray> triangles;
  vtkCellData* from = surface->GetCellData();
  vtkCellData* to = out->GetCellData();
  to->CopyAllocate(from);
  std::map<std::pair<vtkIdType, vtkIdType>, vtkIdType> middles;
  const auto middle = [&](vtkIdType i, vtkIdType j) {
    const auto key = std::minmax(i, j);
    auto it = middles.find(key);
    if (it != middles.end())
    {
      return it->second;
    }
    Vec a, b;
    points->GetPoint(i, a.data());
    points->GetPoint(j, b.data());
    const vtkIdType m = points->InsertNextPoint(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]));
    middles.emplace(key, m);
    return m;
  };
  vtkNew<vtkIdList> corners;
  std::vector<std::array<vtkIdType, 3>> pending;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, corners);
    for (vtkIdType k = 1; k + 1 < corners->GetNumberOfIds(); ++k)
    {
      pending.push_back({ corners->GetId(0), corners->GetId(k), corners->GetId(k + 1) });
    }
    while (!pending.empty())
    {
      const std::array<vtkIdType, 3> t = pending.back();
      pending.pop_back();
      int longest = 0;
      double length = 0;
      for (int e = 0; e < 3; ++e)
      {
        Vec a, b;
        points->GetPoint(t[e], a.data());
        points->GetPoint(t[(e + 1) % 3], b.data());
        const double l = Norm(Sub(b, a));
        if (l > length)
        {
          length = l;
          longest = e;
        }
      }
      if (length <= size)
      {
        to->CopyData(from, c, triangles->InsertNextCell(3, t.data()));
        continue;
      }
      // Cut from the opposite corner to the longest edge's middle: two triangles, the same winding.
      const vtkIdType p = t[longest], q = t[(longest + 1) % 3], o = t[(longest + 2) % 3];
      const vtkIdType m = middle(p, q);
      pending.push_back({ p, m, o });
      pending.push_back({ m, q, o });
    }
  }
  out->SetPoints(points);
  out->SetPolys(triangles);
  out->GetFieldData()->ShallowCopy(surface->GetFieldData());
  return out;
}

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
  vtkNew<vtkXMLPolyDataReader> wallsReader;
  vtkStringArray* wallsFile = particles
    ? vtkStringArray::SafeDownCast(particles->GetFieldData()->GetAbstractArray("walls_file"))
    : nullptr;
  if (!surface && wallsFile && wallsFile->GetNumberOfValues() > 0 && ranks.Rank() == 0)
  {
    // The run reader's particles alone: the walls of their time, which it names.
    wallsReader->SetFileName(wallsFile->GetValue(0).c_str());
    wallsReader->Update();
    surface = wallsReader->GetOutput();
  }
  surface = surface && surface->GetNumberOfCells() > 0 ? surface : nullptr;
  if (!ranks.Any(surface != nullptr))
  {
    vtkErrorMacro("No surface: connect one to the Surface input, or give a run's particles (the "
                  "run reader's first output), whose walls are then read.");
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
    searched = greensand::PointCloud(x);
  }
  if (!surface)
  {
    return 1; // another rank's piece holds the surface
  }
  vtkSmartPointer<vtkPolyData> refined;
  if (this->CellSize > 0)
  {
    refined = Refined(surface, this->CellSize);
    surface = refined;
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

  // Wall Auto: the patterns' cells when there are any, else every cell.
  int only = this->Wall;
  if (only == AUTO)
  {
    only = ALL;
    for (vtkIdType c = 0; wall && c < cells && only == ALL; ++c)
    {
      only = static_cast<int>(wall->GetTuple1(c)) == 3 ? 3 : ALL;
    }
  }
  long long surfacePoints = 0; // the points sampled on the surface (each through the layer)
  std::atomic<vtkIdType> done(0);
#pragma omp parallel reduction(+ : surfacePoints)
  {
    vtkNew<vtkIdList> near;
    std::vector<Vec> points;
    const double depth = 0.5 * t;
#pragma omp for schedule(dynamic, 16)
    for (vtkIdType c = 0; c < cells; ++c)
    {
#ifdef _OPENMP
      if (omp_get_thread_num() == 0)
#endif
      {
        this->UpdateProgress(static_cast<double>(done.load()) / cells); // the GUI's progress bar
      }
      ++done;
      if (n == 0 || (only != ALL && (!wall || static_cast<int>(wall->GetTuple1(c)) != only)))
      {
        continue;
      }
      // The cell as triangles, each sampled by points standing for equal shares of its area, at
      // depthSamples heights through the layer, on both sides.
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
        Vec normal = Cross(Sub(b, a), Sub(d, a));
        const double twiceArea = Norm(normal);
        if (!(twiceArea > 0))
        {
          continue;
        }
        for (double& v : normal)
        {
          v /= twiceArea;
        }
        TriangleSamples(a, b, d, h, points);
        surfacePoints += static_cast<long long>(points.size());
        const double weight = 0.5 * twiceArea / static_cast<double>(points.size());
        area[c] += 0.5 * twiceArea;
        for (int e = 0; e < 3; ++e)
        {
          weighted[e] += 0.5 * twiceArea * (a[e] + b[e] + d[e]) / 3;
          normalSum[e] += 0.5 * twiceArea * normal[e];
        }
        for (const Vec& q : points)
        {
          for (int s = 0; s < 2; ++s)
          {
            // The spheres that can hold a point of this column through the layer, found once.
            const double side = s == 0 ? 1.0 : -1.0;
            const Vec mid = { q[0] + side * depth * normal[0], q[1] + side * depth * normal[1],
              q[2] + side * depth * normal[2] };
            locator->FindPointsWithinRadius(rmax + depth, mid.data(), near);
            const vtkIdType found = near->GetNumberOfIds();
            for (int z = 0; z < depthSamples && found > 0; ++z)
            {
              const double off = side * t * (z + 0.5) / depthSamples;
              const Vec p = { q[0] + off * normal[0], q[1] + off * normal[1], q[2] + off * normal[2] };
              for (vtkIdType m = 0; m < found; ++m)
              {
                const vtkIdType i = near->GetId(m);
                const double dx = p[0] - x[3 * i], dy = p[1] - x[3 * i + 1], dz = p[2] - x[3 * i + 2];
                if (dx * dx + dy * dy + dz * dz < r[i] * r[i])
                {
                  inside[s] += weight;
                  break;
                }
              }
            }
          }
          samples += weight * depthSamples;
        }
      }
      // No sand on either side (a wall above the bed): left out, as the cells not measured.
      if (samples > 0 && std::max(inside[0], inside[1]) > 0)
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
  // The cells left out (not measured, or no sand by them) are NaN and hidden: drawn, they would
  // take the colour map's NaN colour, which reads as a value.
  vtkNew<vtkUnsignedCharArray> mask;
  mask->SetName(vtkDataSetAttributes::GhostArrayName());
  mask->SetNumberOfTuples(cells);
  double measuredArea = 0, solidArea = 0;
  for (vtkIdType c = 0; c < cells; ++c)
  {
    solidArray->SetValue(c, solid[c]);
    voidArray->SetValue(c, 1 - solid[c]);
    density->SetValue(c, solid[c] * this->GrainDensity);
    mask->SetValue(c, std::isnan(solid[c]) ? vtkDataSetAttributes::HIDDENCELL : 0);
    if (!std::isnan(solid[c]))
    {
      measuredArea += area[c];
      solidArea += area[c] * solid[c];
    }
  }
  output->GetCellData()->AddArray(mask);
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
  vtkNew<vtkDoubleArray> mean;
  mean->SetName("mean_solid_fraction"); // over the measured cells, by area
  mean->InsertNextValue(measuredArea > 0 ? solidArea / measuredArea : std::numeric_limits<double>::quiet_NaN());
  output->GetFieldData()->AddArray(mean);
  vtkNew<vtkDoubleArray> sampled;
  sampled->SetName("surface_sample_points"); // the cost: each sampled through the layer, both sides
  sampled->InsertNextValue(static_cast<double>(surfacePoints));
  output->GetFieldData()->AddArray(sampled);
  return 1;
}
