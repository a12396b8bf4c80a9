// Times the GreenSand filters on synthetic packings of 1e5 and 1e6 particles and measures the
// voxel split's accuracy against exact cap volumes. Writes a Markdown report (argv[1], default
// bench/plugin/results.md) with the machine, threads, commit and figures.
//
// Packing: a face-centred cubic lattice (the densest packing, 12 neighbours, so the
// coordination search is at its busiest), positions jittered by 2% of the radius and radii
// 1.02-1.06 times the touching radius (most neighbours overlap), inside a cube. Targets: coordination and layers < 1 s at 1e6,
// voxel void fraction < 2 s at 1e6 with 64^3 voxels.
#include <vtkGreenSandCoordination.h>
#include <vtkGreenSandLayers.h>
#include <vtkGreenSandVoidFraction.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt64Array.h>

#ifdef _OPENMP
#include <omp.h>
#endif
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
vtkSmartPointer<vtkPolyData> Packing(int cells, double r)
{
  const double a = 2.0 * std::sqrt(2.0) * r;
  const double basis[4][3] = { { 0, 0, 0 }, { 0.5, 0.5, 0 }, { 0.5, 0, 0.5 }, { 0, 0.5, 0.5 } };
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> jitter(-0.02 * r, 0.02 * r), spread(1.02, 1.06);
  const vtkIdType n = 4LL * cells * cells * cells;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("radius");
  radius->SetNumberOfTuples(n);
  vtkNew<vtkTypeInt64Array> id;
  id->SetName("id");
  id->SetNumberOfTuples(n);
  vtkIdType k = 0;
  for (int z = 0; z < cells; ++z)
    for (int y = 0; y < cells; ++y)
      for (int x = 0; x < cells; ++x)
        for (const auto& b : basis)
        {
          pts->SetPoint(k, (x + b[0]) * a + jitter(rng), (y + b[1]) * a + jitter(rng),
            (z + b[2]) * a + jitter(rng));
          radius->SetValue(k, r * spread(rng));
          id->SetValue(k, k);
          ++k;
        }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(pts);
  pd->GetPointData()->AddArray(radius);
  pd->GetPointData()->AddArray(id);
  return pd;
}

// Best and median of `reps` runs (s).
std::pair<double, double> Time(const std::function<void()>& f, int reps)
{
  std::vector<double> t;
  for (int i = 0; i < reps; ++i)
  {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return { t.front(), t[t.size() / 2] };
}

std::string Shell(const std::string& cmd)
{
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r"))
  {
    char buf[256];
    while (fgets(buf, sizeof(buf), p))
    {
      out += buf;
    }
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' '))
  {
    out.pop_back();
  }
  return out;
}

// Error, as a fraction of the sphere's volume, of the volume put beyond a voxel face at
// distance d from the centre (worst over d in (0, R) and the two axes x and y).
double CapError(int samples)
{
  double worst = 0;
  for (int step = 1; step < 20; ++step)
  {
    const double d = step / 20.0;
    vtkNew<vtkPoints> p;
    p->InsertNextPoint(4.0 - d, 2.0, 2.0);
    vtkNew<vtkDoubleArray> r;
    r->SetName("radius");
    r->InsertNextValue(1.0);
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(p);
    pd->GetPointData()->AddArray(r);
    vtkNew<vtkGreenSandVoidFraction> f;
    f->SetInputData(pd);
    f->SetRegionMode(vtkGreenSandVoidFraction::BOX);
    const double b[6] = { 0, 8, 0, 4, 0, 4 };
    f->SetBounds(b);
    f->SetVoxelSize(4.0);
    f->SetSamplesPerDiameter(samples);
    f->SetComputeProfile(false);
    f->Update();
    auto* img = vtkImageData::SafeDownCast(f->GetOutputDataObject(1));
    const double beyond = img->GetCellData()->GetArray("solid_fraction")->GetComponent(1, 0) * 64;
    const double h = 1.0 - d;
    const double cap = M_PI * h * h * (3.0 - h) / 3.0;
    worst = std::max(worst, std::fabs(beyond - cap) / (4.0 * M_PI / 3.0));
  }
  return worst;
}
}

int main(int argc, char** argv)
{
  const std::string outPath =
    argc > 1 ? argv[1] : std::string(GSDEM_SOURCE_DIR) + "/bench/plugin/results.md";
  const int reps = 3;
  int threads = 1;
#ifdef _OPENMP
  threads = omp_get_max_threads();
#endif
  std::ostringstream md;
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof(date), "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  md << "# GreenSand filter benchmark\n\n";
  md << "Produced by `build/bin/gsdem_bench_filters` (bench/plugin/bench_filters.cpp) on " << date
     << ".\n\n";
  md << "| | |\n|---|---|\n";
  md << "| machine | " << Shell("grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'")
     << ", " << sysconf(_SC_NPROCESSORS_ONLN) << " cores |\n";
  md << "| OS | " << Shell(". /etc/os-release && echo $PRETTY_NAME") << " |\n";
  md << "| threads | " << threads << " OpenMP threads (VTK SMP back-end: "
     << vtkSMPTools::GetBackend() << ", not used by these filters) |\n";
  md << "| niceness | " << getpriority(PRIO_PROCESS, 0)
     << " (shared machine: other builds may have been running) |\n";
  md << "| commit | " << Shell("git -C " GSDEM_SOURCE_DIR " rev-parse --short HEAD")
     << (Shell("git -C " GSDEM_SOURCE_DIR " status --porcelain -- pvplugins bench/plugin ':!bench/plugin/results.md'").empty()
            ? ""
            : " (plugin files modified)")
     << " |\n";
  md << "| packing | jittered face-centred cubic, radii 1.02-1.06 x touching (most neighbours overlap), in a cube |\n";
  md << "| load average at start | " << Shell("cut -d' ' -f1-3 /proc/loadavg") << " |\n";
  md << "| filters | defaults: Coordination (tolerance 0, no network); Layer Colouring (5 equal-count "
        "layers; input without time, so one pass builds the reference and assigns); Void "
        "Fraction (auto region = box around the spheres, 16 samples per diameter) |\n";

  md << "| timing | best / median of " << reps << " runs, wall clock, Release build |\n\n";

  md << "| particles | Coordination Number | Layer Colouring | Void Fraction 64^3 voxels | "
        "Void Fraction global + profile | mean coordination |\n";
  md << "|---:|---:|---:|---:|---:|---:|\n";
  for (int cells : { 29, 63 }) // 4 * 29^3 = 97,556 and 4 * 63^3 = 1,000,188 particles
  {
    auto pd = Packing(cells, 0.5e-3);
    const vtkIdType n = pd->GetNumberOfPoints();
    std::cerr << "packing of " << n << " particles\n";

    vtkNew<vtkGreenSandCoordination> cn;
    cn->SetInputData(pd);
    auto tc = Time([&] { cn->Modified(); cn->Update(); }, reps);
    const double mean =
      vtkPolyData::SafeDownCast(cn->GetOutputDataObject(0))->GetFieldData()->GetArray("mean_coordination")->GetComponent(0, 0);

    vtkNew<vtkGreenSandLayers> layers;
    layers->SetInputData(pd);
    auto tl = Time([&] { layers->Modified(); layers->Update(); }, reps);

    vtkNew<vtkGreenSandVoidFraction> vox;
    vox->SetInputData(pd);
    vox->SetDivisions(64, 64, 64);
    vox->SetComputeProfile(false);
    auto tv = Time([&] { vox->Modified(); vox->Update(); }, reps);
    int dims[3];
    vtkImageData::SafeDownCast(vox->GetOutputDataObject(1))->GetDimensions(dims);

    vtkNew<vtkGreenSandVoidFraction> glob;
    glob->SetInputData(pd);
    glob->SetComputeVoxels(false);
    auto tg = Time([&] { glob->Modified(); glob->Update(); }, reps);

    char row[512];
    std::snprintf(row, sizeof(row),
      "| %lld | %.3f / %.3f s | %.3f / %.3f s | %.3f / %.3f s (%dx%dx%d) | %.3f / %.3f s | %.2f |\n",
      static_cast<long long>(n), tc.first, tc.second, tl.first, tl.second, tv.first, tv.second,
      dims[0] - 1, dims[1] - 1, dims[2] - 1, tg.first, tg.second, mean);
    md << row;
    std::cerr << row;
  }

  md << "\nTargets at 1e6 particles: coordination and layers < 1 s, voxels < 2 s at 64^3.\n\n";
  md << "## Voxel split accuracy\n\n";
  md << "Worst error of the volume put beyond a voxel face, over face distances 0.05R..0.95R "
        "along x (exact spherical-cap volume as reference; z faces are split exactly per "
        "column, and every sphere deposits exactly its volume):\n\n";
  md << "| samples per diameter | worst error (fraction of the sphere's volume) |\n|---:|---:|\n";
  for (int s : { 8, 16, 32, 64 })
  {
    char row[128];
    std::snprintf(row, sizeof(row), "| %d | %.2e |\n", s, CapError(s));
    md << row;
  }
  std::ofstream(outPath) << md.str();
  std::cout << md.str();
  return 0;
}
