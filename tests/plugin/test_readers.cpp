// The two readers through VTK alone, on files written here: a LIGGGHTS dump (one file with
// three snapshots, and a numbered series) and a small gsdem run directory.
#include "packings.h"

#include <vtkGreenSandLayers.h>
#include <vtkGreenSandRunReader.h>
#include <vtkLIGGGHTSDumpReader.h>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkLogger.h>
#include <vtkIntArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringOutputWindow.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkXMLPolyDataWriter.h>

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <vector>
#include <string>
#include <sys/stat.h>

namespace
{
const std::string dir = GSDEM_PLUGIN_TEST_DIR;

// One snapshot of a LIGGGHTS `dump custom` with its columns in a peer's order; with `time`,
// as LAMMPS writes it with dump_modify units/time yes (UNITS and TIME before TIMESTEP).
void WriteSnapshot(std::ostream& o, long long step, int n, bool time)
{
  if (time)
  {
    o << "ITEM: UNITS\nsi\nITEM: TIME\n" << step * 1e-6 << "\n";
  }
  o << "ITEM: TIMESTEP\n" << step << "\n";
  o << "ITEM: NUMBER OF ATOMS\n" << n << "\n";
  o << "ITEM: BOX BOUNDS ff ff ff\n-0.025 0.025\n-0.025 0.025\n0 0.17\n";
  o << "ITEM: ATOMS id type x y z ix vx vy vz fx fy fz omegax omegay omegaz radius c_p[1] c_p[2] c_p[3] mass\n";
  for (int i = n; i >= 1; --i) // written in reverse id order
  {
    const double z = 0.001 * i + 1e-7 * step;
    o << i << " " << 1 + i % 3 << " 0.001 -0.002 " << z << " 0 0.1 0.2 " << -0.3 * i << " 1 2 3 "
      << "4 5 6 " << 0.0005 * (1 + i % 3) << " 7 8 9 " << 1e-6 * i << "\n";
  }
}

vtkSmartPointer<vtkPolyData> ReadAt(vtkLIGGGHTSDumpReader* r, double t)
{
  r->UpdateTimeStep(t);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->ShallowCopy(r->GetOutput());
  return pd;
}
}

TEST_CASE("dump reader: one file, three snapshots, columns by name", "[plugin][readers]")
{
  const std::string file = dir + "/sand.lammpstrj";
  {
    std::ofstream o(file);
    WriteSnapshot(o, 0, 10, false);
    WriteSnapshot(o, 1000, 10, false);
    WriteSnapshot(o, 2000, 10, false);
  }
  vtkNew<vtkLIGGGHTSDumpReader> r;
  REQUIRE(r->CanReadFile(file.c_str()) == 1);
  r->SetFileName(file.c_str());
  r->SetTimeStepSize(1e-6);
  r->UpdateInformation();
  REQUIRE(r->GetNumberOfSnapshots() == 3);
  vtkInformation* info = r->GetOutputInformation(0);
  REQUIRE(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) == 3);
  CHECK(info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS())[2] == Approx(2000e-6));

  auto pd = ReadAt(r, 1000e-6);
  REQUIRE(pd->GetNumberOfPoints() == 10);
  CHECK(pd->GetFieldData()->GetArray("timestep")->GetComponent(0, 0) == 1000);
  auto* id = pd->GetPointData()->GetArray("id");
  REQUIRE(id != nullptr);
  CHECK(std::string(id->GetClassName()) == "vtkTypeInt64Array");
  CHECK(id->GetComponent(0, 0) == 10); // file order kept
  CHECK(pd->GetPoint(0)[2] == Approx(0.010 + 1e-4));
  auto* v = pd->GetPointData()->GetArray("velocity");
  REQUIRE(v != nullptr);
  CHECK(v->GetComponent(0, 2) == Approx(-3.0));
  CHECK(pd->GetPointData()->GetArray("force")->GetComponent(0, 1) == 2.0);
  CHECK(pd->GetPointData()->GetArray("angular_velocity")->GetComponent(0, 0) == 4.0);
  CHECK(pd->GetPointData()->GetArray("c_p")->GetComponent(0, 2) == 9.0);
  CHECK(pd->GetPointData()->GetArray("radius")->GetComponent(0, 0) == Approx(0.0005 * 2));
  CHECK(pd->GetPointData()->GetArray("type")->GetComponent(0, 0) == 2);
  CHECK(pd->GetPointData()->GetArray("mass") != nullptr);
  CHECK(pd->GetPointData()->GetArray("ix") != nullptr);
  CHECK(pd->GetNumberOfVerts() == 10);
}

TEST_CASE("dump reader: numbered series, LAMMPS ITEM: TIME before TIMESTEP", "[plugin][readers]")
{
  mkdir((dir + "/series").c_str(), 0755);
  for (long long step : { 2000LL, 0LL, 500LL })
  {
    std::ofstream o(dir + "/series/dump." + std::to_string(step) + ".liggghts");
    WriteSnapshot(o, step, 4, true);
  }
  vtkNew<vtkLIGGGHTSDumpReader> r;
  REQUIRE(r->CanReadFile((dir + "/series/dump.500.liggghts").c_str()) == 1);
  r->SetFileName((dir + "/series/dump.500.liggghts").c_str());
  r->UpdateInformation();
  REQUIRE(r->GetNumberOfSnapshots() == 3);
  const double* t = r->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  CHECK(t[0] == 0.0);
  CHECK(t[1] == Approx(500e-6));
  CHECK(t[2] == Approx(2000e-6));
  auto pd = ReadAt(r, 2000e-6);
  CHECK(pd->GetFieldData()->GetArray("timestep")->GetComponent(0, 0) == 2000);
  r->SetReadSeries(false);
  r->UpdateInformation();
  CHECK(r->GetNumberOfSnapshots() == 1);
}

TEST_CASE("dump reader: LAMMPS times in one file belong to the right snapshot", "[plugin][readers]")
{
  const std::string file = dir + "/timed.dump";
  {
    std::ofstream o(file);
    WriteSnapshot(o, 100, 2, true);
    WriteSnapshot(o, 300, 2, true);
  }
  vtkNew<vtkLIGGGHTSDumpReader> r;
  r->SetFileName(file.c_str());
  r->SetReadSeries(false);
  r->UpdateInformation();
  REQUIRE(r->GetNumberOfSnapshots() == 2);
  const double* t = r->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  CHECK(t[0] == Approx(100e-6));
  CHECK(t[1] == Approx(300e-6));
  CHECK(ReadAt(r, 300e-6)->GetFieldData()->GetArray("timestep")->GetComponent(0, 0) == 300);
}

namespace
{
// What a read gave: the reader's errors and warnings (caught, not printed) and, of one dump, the
// points of its first snapshot.
struct DumpRead
{
  std::string errors, warnings;
  vtkIdType points = 0;
};

// An algorithm's errors and warnings, caught into `got` (not printed) while the catcher lives.
struct Caught
{
  vtkNew<vtkCallbackCommand> catcher;
  Caught(vtkObject* algorithm, DumpRead& got)
  {
    catcher->SetClientData(&got);
    catcher->SetCallback([](vtkObject*, unsigned long event, void* client, void* message) {
      auto* g = static_cast<DumpRead*>(client);
      (event == vtkCommand::ErrorEvent ? g->errors : g->warnings) += static_cast<const char*>(message);
    });
    algorithm->AddObserver(vtkCommand::ErrorEvent, catcher);
    algorithm->AddObserver(vtkCommand::WarningEvent, catcher);
  }
};

DumpRead ReadDump(const std::string& file, bool series = false)
{
  vtkNew<vtkLIGGGHTSDumpReader> r;
  DumpRead got;
  const Caught caught(r, got);
  r->SetFileName(file.c_str());
  r->SetReadSeries(series);
  r->Update();
  got.points = r->GetOutput()->GetNumberOfPoints();
  return got;
}

std::string DumpText(int atoms = 10)
{
  std::ostringstream o;
  WriteSnapshot(o, 0, atoms, false);
  WriteSnapshot(o, 1000, atoms, false);
  return o.str();
}

void WriteText(const std::string& file, const std::string& text)
{
  std::ofstream(file, std::ios::binary) << text;
}

std::string Replaced(std::string text, const std::string& from, const std::string& to)
{
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// The executive's own "returned failure" lines would flood the log: VTK's output goes to a string
// while a test reads bad files (the reader's own messages reach ReadDump's observer).
struct QuietVtk
{
  vtkSmartPointer<vtkOutputWindow> previous = vtkOutputWindow::GetInstance();
  vtkNew<vtkStringOutputWindow> swallow;
  QuietVtk()
  {
    vtkOutputWindow::SetInstance(swallow);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
  ~QuietVtk()
  {
    vtkOutputWindow::SetInstance(previous);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_INFO);
  }
};
}

TEST_CASE("dump reader: a count of atoms that cannot be is an error naming the line", "[plugin][readers]")
{
  // Each used to abort pvpython (-1, INT64_MIN: std::length_error), allocate gigabytes for a 7 KB
  // file (1e8, 1e9) or hang skipping lines that are not there (1e12).
  QuietVtk quiet;
  const std::string file = dir + "/bad_count.dump";
  for (const char* count : { "-1", "-9223372036854775808", "100000000", "1000000000", "1000000000000",
         "99999999999999999999", "12abc", "3.5", "" })
  {
    INFO("NUMBER OF ATOMS " << count);
    WriteText(file, Replaced(DumpText(), "ITEM: NUMBER OF ATOMS\n10\n",
                      std::string("ITEM: NUMBER OF ATOMS\n") + count + "\n"));
    const DumpRead got = ReadDump(file);
    CHECK_THAT(got.errors, Catch::Contains("line 4") && Catch::Contains("NUMBER OF ATOMS") &&
                 Catch::Contains("bad_count.dump"));
    CHECK(got.points == 0);
  }
}

TEST_CASE("dump reader: a value that is not a number, or a short row, is an error naming line and column", "[plugin][readers]")
{
  QuietVtk quiet;
  const std::string file = dir + "/bad_value.dump";
  // Line 10 is the first atom row: "10 2 0.001 -0.002 0.01 ..."; its x (column 3) made text.
  WriteText(file, Replaced(DumpText(), "10 2 0.001", "10 2 zero"));
  DumpRead got = ReadDump(file);
  CHECK_THAT(got.errors, Catch::Contains("line 10") && Catch::Contains("column 'x'") && Catch::Contains("'zero'"));
  CHECK(got.points == 0);
  // A row cut after its third value: the fourth column (y) is missing.
  const std::string text = DumpText();
  const size_t row = text.find("\n9 1 0.001") + 1;
  const size_t cut = text.find(" -0.002", row);
  WriteText(file, text.substr(0, cut) + text.substr(text.find('\n', row)));
  got = ReadDump(file);
  CHECK_THAT(got.errors, Catch::Contains("line 11") && Catch::Contains("column 'y' is missing"));
}

TEST_CASE("dump reader: one damaged file of a series is left out with a warning, the others read", "[plugin][readers]")
{
  QuietVtk quiet;
  mkdir((dir + "/damaged").c_str(), 0755);
  for (long long step : { 0LL, 500LL, 1000LL })
  {
    std::ostringstream o;
    WriteSnapshot(o, step, 4, false);
    WriteText(dir + "/damaged/dump." + std::to_string(step) + ".liggghts",
      step == 500 ? Replaced(o.str(), "ATOMS\n4\n", "ATOMS\n-1\n") : o.str());
  }
  vtkNew<vtkLIGGGHTSDumpReader> r;
  r->SetFileName((dir + "/damaged/dump.0.liggghts").c_str());
  const DumpRead got = ReadDump(dir + "/damaged/dump.0.liggghts", true);
  CHECK(got.errors.empty());
  CHECK(got.points == 4);
  CHECK_THAT(got.warnings, Catch::Contains("dump.500.liggghts") && Catch::Contains("left out"));
  r->UpdateInformation();
  CHECK(r->GetNumberOfSnapshots() == 2);
}

TEST_CASE("dump reader: a step cut short, as a running job leaves it, is an error and empty, and Layer Colouring returns",
  "[plugin][readers]")
{
  QuietVtk quiet;
  std::ostringstream o;
  WriteSnapshot(o, 0, 6, false);
  WriteSnapshot(o, 1000, 6, false);
  WriteSnapshot(o, 2000, 6, false);
  std::string text = o.str();
  text.resize(text.size() - 30); // the last row ends within its values
  const std::string file = dir + "/running.dump";
  WriteText(file, text);
  vtkNew<vtkLIGGGHTSDumpReader> r;
  r->SetFileName(file.c_str());
  vtkNew<vtkGreenSandLayers> layers;
  layers->SetInputConnection(r->GetOutputPort());
  layers->SetReferenceTimeIndex(0);
  // The reference step reads, the step asked for does not: VTK's executive asked for it for ever
  // while the reader failed the step.
  layers->UpdateTimeStep(2000);
  CHECK(vtkPolyData::SafeDownCast(layers->GetOutputDataObject(0))->GetNumberOfPoints() == 0);
  CHECK(ReadDump(file).errors.empty()); // the first step reads
  layers->UpdateTimeStep(1000);
  auto* pd = vtkPolyData::SafeDownCast(layers->GetOutputDataObject(0));
  REQUIRE(pd->GetNumberOfPoints() == 6);
  CHECK(pd->GetPointData()->GetArray("layer") != nullptr);
}

namespace
{
// One seeded mutation of a text file: a line removed, repeated or swapped, a token replaced by an
// extreme, a wrong type or nothing, the text cut at a random byte, bytes scrambled.
std::string Mutated(const std::string& base, std::mt19937& rng)
{
  std::vector<std::string> m;
  {
    std::istringstream in(base);
    for (std::string l; std::getline(in, l);)
    {
      m.push_back(l);
    }
  }
  const char* tokens[] = { "-1", "0", "1e12", "-9223372036854775808", "9223372036854775807", "nan",
    "inf", "1e400", "abc", "", "ITEM: ATOMS", "ITEM: TIMESTEP", "ITEM: NUMBER OF ATOMS", "\t", "x y z",
    "{", "}", "[", "]", "\"", "<", "/>", "null", "[1]", "{}" };
  auto any = [&](size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); };
  const int kind = static_cast<int>(any(5));
  if (kind == 0)
  {
    m.erase(m.begin() + any(m.size()));
  }
  else if (kind == 1)
  {
    const size_t at = any(m.size());
    m.insert(m.begin() + at, m[at]);
  }
  else if (kind == 2)
  {
    std::swap(m[any(m.size())], m[any(m.size())]);
  }
  else if (kind == 3)
  {
    std::string& l = m[any(m.size())];
    std::istringstream in(l);
    std::vector<std::string> words;
    for (std::string w; in >> w;)
    {
      words.push_back(w);
    }
    if (words.empty())
    {
      words.emplace_back();
    }
    words[any(words.size())] = tokens[any(std::size(tokens))];
    l.clear();
    for (const auto& w : words)
    {
      l += (l.empty() ? "" : " ") + w;
    }
  }
  std::string text;
  for (const auto& l : m)
  {
    text += l + "\n";
  }
  if (kind == 4)
  {
    text.resize(any(text.size()));
    if (!text.empty() && any(2))
    {
      text[any(text.size())] = static_cast<char>(any(256));
    }
  }
  return text;
}
}

TEST_CASE("dump reader: 200 mutated dumps give data or a reader error, never an abort or a hang", "[plugin][readers][fuzz]")
{
  QuietVtk quiet;
  const std::string file = dir + "/mutant.dump";
  const std::string base = DumpText(6);
  std::mt19937 rng(20261216);
  int errors = 0, read = 0;
  for (int k = 0; k < 200; ++k)
  {
    WriteText(file, Mutated(base, rng));
    const DumpRead got = ReadDump(file);
    errors += !got.errors.empty();
    read += got.errors.empty() && got.points > 0;
    // A read that succeeded has at most the atoms the file names.
    CHECK(got.points <= 6);
  }
  // Both outcomes occur: the mutations are not all harmless, nor all fatal.
  CHECK(errors > 10);
  CHECK(read > 10);
}

namespace
{
// A small run directory as gsdem writes it: 3 snapshots of 8, 27 and 64 elements, the walls with
// the plate, history.csv and run.json.
void WriteRun(const std::string& run)
{
  mkdir(run.c_str(), 0755);
  mkdir((run + "/particles").c_str(), 0755);
  mkdir((run + "/walls").c_str(), 0755);
  const double times[3] = { 0.0, 0.01, 0.02 };
  std::ofstream pvd(run + "/particles.pvd"), wpvd(run + "/walls.pvd");
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  wpvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (int k = 0; k < 3; ++k)
  {
    char name[64];
    std::snprintf(name, sizeof(name), "particles/particles_%06d.vtp", k);
    auto pd = packings::SimpleCubic(2 + k, 1e-3); // 8, 27, 64 particles
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(pd);
    w->SetFileName((run + "/" + name).c_str());
    w->Write();
    pvd << "<DataSet timestep=\"" << times[k] << "\" part=\"0\" file=\"" << name << "\"/>\n";
    std::snprintf(name, sizeof(name), "walls/walls_%06d.vtp", k);
    auto walls = packings::SimpleCubic(1, 0.025);
    vtkNew<vtkDoubleArray> plate;
    plate->SetName("plate_z_m");
    plate->InsertNextValue(0.1 - k * 0.01);
    walls->GetFieldData()->AddArray(plate);
    w->SetInputData(walls);
    w->SetFileName((run + "/" + name).c_str());
    w->Write();
    wpvd << "<DataSet timestep=\"" << times[k] << "\" part=\"0\" file=\"" << name << "\"/>\n";
  }
  pvd << "</Collection>\n</VTKFile>\n";
  wpvd << "</Collection>\n</VTKFile>\n";
  pvd.close();
  wpvd.close();
  {
    std::ofstream h(run + "/history.csv");
    h << "time_s,phase,plate_z_m,plate_pressure_Pa,side_pressure_Pa,bottom_pressure_Pa,"
         "void_fraction,kinetic_energy_J,contacts,mean_coordination\n";
    h << "0,fill,0.1,0,0,0,0.6,1e-3,10,2.5\n0.01,squeeze,0.09,1e5,5e4,8e4,0.55,1e-4,20,3.5\n"
         "0.02,hold,0.08,9.8e5,4e5,7e5,0.5,1e-5,30,4.5\n";
    std::ofstream j(run + "/run.json");
    j << R"({"scene": {"name": "test"}, "flask": {"radius_m": 0.025, "height_m": 0.17},
      "elements": 64, "dt_s": 1e-6, "steps": 20000, "version": "0.1.0",
      "outputs": {"particles": "particles.pvd", "walls": "walls.pvd", "history": "history.csv"}})";
  }
}
}

TEST_CASE("run reader: particles, walls and history of a run directory", "[plugin][readers]")
{
  const std::string run = dir + "/run";
  WriteRun(run);
  vtkNew<vtkGreenSandRunReader> r;
  REQUIRE(r->CanReadFile((run + "/run.json").c_str()) == 1);
  REQUIRE(r->CanReadFile((run + "/history.csv").c_str()) == 0);
  r->SetFileName((run + "/run.json").c_str());
  r->UpdateInformation();
  vtkInformation* info = r->GetOutputInformation(0);
  REQUIRE(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) == 3);
  r->UpdateTimeStep(0.01);
  auto* particles = vtkPolyData::SafeDownCast(r->GetOutputDataObject(0));
  REQUIRE(particles->GetNumberOfPoints() == 27);
  CHECK(vtkPolyData::SafeDownCast(r->GetOutputDataObject(1)) != nullptr); // the walls
  CHECK(particles->GetFieldData()->GetArray("flask_radius_m")->GetComponent(0, 0) == 0.025);
  CHECK(particles->GetFieldData()->GetArray("plate_z_m")->GetComponent(0, 0) == Approx(0.09));
  CHECK(particles->GetPointData()->GetArray("radius") != nullptr);
  auto* hist = vtkTable::SafeDownCast(r->GetOutputDataObject(2));
  REQUIRE(hist->GetNumberOfRows() == 3);
  CHECK(hist->GetNumberOfColumns() == 10);
  CHECK(vtkStringArray::SafeDownCast(hist->GetColumnByName("phase"))->GetValue(2) == "hold");
  CHECK(hist->GetColumnByName("plate_pressure_Pa")->GetVariantValue(2).ToDouble() == 9.8e5);
  // The compaction curve: the squeeze and hold rows only, pressures in MPa, the pressure first.
  auto* curve = vtkTable::SafeDownCast(r->GetOutputDataObject(3));
  REQUIRE(curve->GetNumberOfRows() == 2);
  CHECK(std::string(curve->GetColumnName(0)) == "plate_pressure_MPa");
  CHECK(curve->GetColumnByName("plate_pressure_MPa")->GetVariantValue(0).ToDouble() == Approx(0.1).epsilon(1e-12));
  CHECK(curve->GetColumnByName("plate_pressure_MPa")->GetVariantValue(1).ToDouble() == Approx(0.98).epsilon(1e-12));
  CHECK(curve->GetColumnByName("bottom_pressure_MPa")->GetVariantValue(1).ToDouble() == Approx(0.7).epsilon(1e-12));
  CHECK(curve->GetColumnByName("void_fraction")->GetVariantValue(0).ToDouble() == 0.55);
  CHECK(curve->GetColumnByName("plate_z_mm")->GetVariantValue(1).ToDouble() == Approx(80).epsilon(1e-12));
  CHECK(vtkStringArray::SafeDownCast(curve->GetColumnByName("phase"))->GetValue(0) == "squeeze");
  r->UpdateTimeStep(0.015); // between outputs: the last one before
  CHECK(vtkPolyData::SafeDownCast(r->GetOutputDataObject(0))->GetNumberOfPoints() == 27);
}

TEST_CASE("run reader: the walls updated alone are those of the time they ask for", "[plugin][readers]")
{
  // ParaView updates the walls alone when the particles are hidden: the particles' request is
  // then an old one, and the walls must not be read at its time.
  const std::string run = dir + "/run-walls-alone";
  WriteRun(run);
  vtkNew<vtkGreenSandRunReader> r;
  r->SetFileName((run + "/run.json").c_str());
  r->UpdateTimeStep(0.0); // both outputs at the first snapshot
  const auto plate = [&r] {
    return vtkPolyData::SafeDownCast(r->GetOutputDataObject(1))->GetFieldData()->GetArray("plate_z_m")->GetComponent(0, 0);
  };
  CHECK(plate() == Approx(0.1));
  r->GetOutputInformation(1)->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), 0.02);
  r->Update(1);
  CHECK(plate() == Approx(0.08));
  // And the particles asked again for their own time get it back.
  r->UpdateTimeStep(0.0);
  CHECK(vtkPolyData::SafeDownCast(r->GetOutputDataObject(0))->GetNumberOfPoints() == 8);
}

TEST_CASE("run reader: the fill's outputs get each element's layer of the end of the fill", "[plugin][readers]")
{
  // Two outputs of 8 elements, stored in opposite orders: during the fill (layer -1, as the
  // solver writes it) and at its end (layers 0..3 by height).
  const std::string run = dir + "/run_layers";
  mkdir(run.c_str(), 0755);
  mkdir((run + "/particles").c_str(), 0755);
  std::ofstream pvd(run + "/particles.pvd");
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (int k = 0; k < 2; ++k)
  {
    auto pd = packings::SimpleCubic(2, 1e-3);
    vtkNew<vtkIdTypeArray> id;
    id->SetName("id");
    vtkNew<vtkIntArray> layer;
    layer->SetName("layer");
    for (vtkIdType i = 0; i < 8; ++i)
    {
      const vtkIdType element = k == 0 ? 7 - i : i;
      id->InsertNextValue(element);
      layer->InsertNextValue(k == 0 ? -1 : static_cast<int>(element / 2));
    }
    pd->GetPointData()->AddArray(id);
    pd->GetPointData()->AddArray(layer);
    char name[64];
    std::snprintf(name, sizeof(name), "particles/particles_%06d.vtp", k);
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(pd);
    w->SetFileName((run + "/" + name).c_str());
    w->Write();
    pvd << "<DataSet timestep=\"" << 0.1 * k << "\" part=\"0\" file=\"" << name << "\"/>\n";
  }
  pvd << "</Collection>\n</VTKFile>\n";
  pvd.close();
  std::ofstream(run + "/history.csv") << "time_s,phase,plate_z_m,plate_pressure_Pa,void_fraction\n"
                                         "0,fill,0.1,0,0.8\n0.1,fill,0.05,0,0.6\n0.2,squeeze,0.04,1e5,0.5\n";
  std::ofstream(run + "/run.json") << R"({"outputs": {"particles": "particles.pvd"}})";

  vtkNew<vtkGreenSandRunReader> r;
  r->SetFileName((run + "/run.json").c_str());
  r->UpdateTimeStep(0.0);
  vtkPointData* pd = vtkPolyData::SafeDownCast(r->GetOutputDataObject(0))->GetPointData();
  REQUIRE(pd->GetScalars() == pd->GetArray("layer"));
  for (vtkIdType i = 0; i < 8; ++i)
  {
    CHECK(pd->GetArray("layer")->GetComponent(i, 0) == (7 - i) / 2); // element 7 - i's layer
  }
  r->LayersDuringFillOff();
  r->UpdateTimeStep(0.0);
  pd = vtkPolyData::SafeDownCast(r->GetOutputDataObject(0))->GetPointData();
  CHECK(pd->GetArray("layer")->GetRange(0)[1] == -1); // the file as written
}

TEST_CASE("run reader: a damaged run file is an error naming the file and what is wrong, never an abort or a hang",
  "[plugin][readers]")
{
  QuietVtk quiet;
  struct Damage
  {
    const char* file;  // in the run directory
    std::string text;  // written there instead; empty: a FIFO in its place
    const char* said;  // in the reader's errors (or, for what it can leave out, its warnings)
    bool fatal;        // no particles read
  };
  const std::string run = dir + "/damaged";
  const std::string json = R"({"flask": {"radius_m": 0.025, "height_m": 0.17}, )";
  std::string deep = "<?xml version=\"1.0\"?><VTKFile type=\"Collection\">";
  for (int k = 0; k < 100000; ++k)
  {
    deep += "<a>"; // VTK's parser overflowed the stack on it
  }
  std::string wide = "c0";
  for (int k = 1; k < 100000; ++k)
  {
    wide += ",c" + std::to_string(k);
  }
  const Damage cases[] = {
    { "run.json", json + R"("patterns": [1]})", "patterns[0] is not an object", true },
    { "run.json", json + R"("patterns": ["x"]})", "patterns[0] is not an object", true },
    { "run.json", json + R"("patterns": [{"volume_m3": "x"}]})", "patterns[0].volume_m3 is not a volume in m^3", true },
    { "run.json", json + R"("patterns": {"volume_m3": 1}})", "patterns is not a list", true },
    { "run.json", json + R"("outputs": {"particles": [1]}})", "outputs.particles is not a file name", true },
    { "run.json", json + R"("outputs": {"particles": {}}})", "outputs.particles is not a file name", true },
    { "run.json", json + R"("outputs": {"walls": [1, 2]}})", "outputs.walls is not a file name", true },
    { "run.json", json + R"("outputs": [1]})", "outputs is not an object", true },
    { "run.json", "{\"a\": " + std::string(10000, '[') + std::string(10000, ']') + "}", "is not a JSON object", true },
    { "run.json", "", "run.json' is not a regular file", true },
    { "particles.pvd", deep, "particles.pvd: XML elements nested more than 64 deep", true },
    { "particles/particles_000000.vtp",
      "<?xml version=\"1.0\"?><VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"-7\">",
      "NumberOfPoints=\"-7\" is not a count", true },
    { "history.csv", wide + "\n", "100000 columns, more than the 1000", false },
    { "history.csv", "", "history.csv' is not a regular file", false },
    { "walls.pvd", deep, "walls.pvd: XML elements nested more than 64 deep", false },
  };
  for (const Damage& d : cases)
  {
    INFO(d.file << ": " << d.said);
    std::remove((run + "/run.json").c_str());
    WriteRun(run);
    const std::string path = run + "/" + d.file;
    std::remove(path.c_str());
    if (d.text.empty())
    {
      REQUIRE(mkfifo(path.c_str(), 0644) == 0); // opened, it would wait for a writer for ever
    }
    else
    {
      WriteText(path, d.text);
    }
    vtkNew<vtkGreenSandRunReader> r;
    DumpRead got;
    const Caught caught(r, got);
    // ParaView asks CanReadFile first: a damaged run.json of a run is still the run reader's.
    CHECK(r->CanReadFile((run + "/run.json").c_str()) == (std::string(d.file) == "run.json" && d.text.empty() ? 0 : 1));
    r->SetFileName((run + "/run.json").c_str());
    r->UpdateTimeStep(0.0);
    auto* particles = vtkPolyData::SafeDownCast(r->GetOutputDataObject(0));
    CHECK((d.fatal ? got.errors : got.warnings).find(d.said) != std::string::npos);
    CHECK((particles->GetNumberOfPoints() == 0) == d.fatal);
    std::remove(path.c_str());
  }
}

TEST_CASE("run reader: 300 mutated run.json, particles.pvd and snapshot headers give data or a reader error, never an abort or a hang",
  "[plugin][readers][fuzz]")
{
  QuietVtk quiet;
  const std::string run = dir + "/mutated_run";
  WriteRun(run);
  const char* files[] = { "run.json", "particles.pvd", "particles/particles_000001.vtp" };
  std::string bases[3];
  for (int f = 0; f < 3; ++f)
  {
    std::ifstream in(run + "/" + files[f], std::ios::binary);
    bases[f].assign(std::istreambuf_iterator<char>(in), {});
  }
  std::mt19937 rng(20261223);
  int errors = 0, read = 0;
  for (int k = 0; k < 300; ++k)
  {
    const int f = k % 3;
    WriteText(run + "/" + files[f], Mutated(bases[f], rng));
    vtkNew<vtkGreenSandRunReader> r;
    DumpRead got;
    const Caught caught(r, got);
    r->SetFileName((run + "/run.json").c_str());
    r->UpdateTimeStep(0.01);
    const vtkIdType points = vtkPolyData::SafeDownCast(r->GetOutputDataObject(0))->GetNumberOfPoints();
    errors += !got.errors.empty();
    read += got.errors.empty() && points > 0;
    CHECK(points <= 64); // at most the largest snapshot's elements
    WriteText(run + "/" + files[f], bases[f]);
  }
  CHECK(errors > 10);
  CHECK(read > 10);
}
