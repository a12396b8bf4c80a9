#include "vtkGreenSandRunReader.h"

#include "GreenSandUtilities.h"
#include "input/xml_markup.hpp"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleKey.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkDataArraySelection.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"
#include "vtkXMLPPolyDataReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtk_jsoncpp.h"
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include <sys/stat.h>

vtkStandardNewMacro(vtkGreenSandRunReader);
vtkInformationKeyMacro(vtkGreenSandRunReader, FILL_END_TIME, Double);

namespace
{
struct Series
{
  std::vector<double> Times;
  std::vector<std::string> Files; // absolute paths

  // The last entry at or before t (the first one if t precedes them all).
  int Index(double t) const
  {
    if (this->Times.empty())
    {
      return -1;
    }
    const double eps = 1e-12 * std::max(1.0, std::fabs(t));
    auto it = std::upper_bound(this->Times.begin(), this->Times.end(), t + eps);
    return std::max(0, static_cast<int>(it - this->Times.begin()) - 1);
  }

  // The first entry at or after t, -1 if none.
  int IndexAtOrAfter(double t) const
  {
    const double eps = 1e-12 * std::max(1.0, std::fabs(t));
    auto it = std::lower_bound(this->Times.begin(), this->Times.end(), t - eps);
    return it == this->Times.end() ? -1 : static_cast<int>(it - this->Times.begin());
  }
};

// Whether `path` is a file to read: a regular one (opening a FIFO would wait for a writer for
// ever; a directory reads as nothing).
bool IsRegularFile(const std::string& path)
{
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// What in an XML file of a run (.pvd, .vtp, a .pvtp and its pieces) VTK's parser would not
// survive, or that is not a file at all; empty when nothing (the solver's check: xml_markup.hpp).
std::string XmlProblem(const std::string& path)
{
  if (!IsRegularFile(path))
  {
    return "'" + path + "' is not a regular file";
  }
  return gsdem::xml_markup_problem(path);
}

// A .pvd collection: <DataSet timestep="..." file="..."/> entries, sorted by time. What is wrong
// with the file, or empty.
std::string ReadPVD(const std::string& path, Series& s)
{
  s = Series();
  if (!vtksys::SystemTools::FileExists(path, true))
  {
    return "'" + path + "' does not exist";
  }
  const std::string problem = XmlProblem(path);
  if (!problem.empty())
  {
    return problem;
  }
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(path.c_str());
  if (!parser->Parse() || !parser->GetRootElement())
  {
    return "'" + path + "' is not XML";
  }
  vtkXMLDataElement* coll = parser->GetRootElement()->FindNestedElementWithName("Collection");
  if (!coll)
  {
    return "'" + path + "' has no <Collection> of snapshots";
  }
  const std::string dir = vtksys::SystemTools::GetFilenamePath(path);
  std::vector<std::pair<double, std::string>> entries;
  for (int k = 0; k < coll->GetNumberOfNestedElements(); ++k)
  {
    vtkXMLDataElement* e = coll->GetNestedElement(k);
    const char* file = e->GetAttribute("file");
    if (!file || std::string(e->GetName()) != "DataSet")
    {
      continue;
    }
    const char* ts = e->GetAttribute("timestep");
    const double t = ts ? std::atof(ts) : static_cast<double>(entries.size());
    const std::string f = vtksys::SystemTools::FileIsFullPath(file) ? file : dir + "/" + file;
    entries.emplace_back(t, f);
  }
  std::stable_sort(entries.begin(), entries.end(),
    [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& e : entries)
  {
    s.Times.push_back(e.first);
    s.Files.push_back(e.second);
  }
  return "";
}

// history.csv: a header of names, then rows; numeric columns as doubles, others as text. A file
// that is not a history leaves the table empty and says why in `problem`.
vtkSmartPointer<vtkTable> ReadCSV(const std::string& path, std::string& problem)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  if (!IsRegularFile(path))
  {
    problem = vtksys::SystemTools::FileExists(path) ? "'" + path + "' is not a regular file" : "";
    return table;
  }
  std::ifstream in(path);
  std::string line;
  if (!in || !std::getline(in, line))
  {
    return table;
  }
  auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::stringstream ss(l);
    std::string item;
    while (std::getline(ss, item, ','))
    {
      f.push_back(greensand::Trim(item));
    }
    return f;
  };
  const std::vector<std::string> names = split(line);
  // A run's history has about 40 columns; a table's columns are added one by one, each at a cost
  // that grows with those before it (a header of 10^5 names took minutes).
  constexpr size_t kMaxColumns = 1000;
  if (names.size() > kMaxColumns)
  {
    problem = "'" + path + "' has " + std::to_string(names.size()) + " columns, more than the " +
      std::to_string(kMaxColumns) + " a run's history could have: not read";
    return table;
  }
  std::vector<std::vector<std::string>> cells(names.size());
  while (std::getline(in, line))
  {
    if (greensand::Trim(line).empty())
    {
      continue;
    }
    std::vector<std::string> f = split(line);
    f.resize(names.size());
    for (size_t c = 0; c < names.size(); ++c)
    {
      cells[c].push_back(f[c]);
    }
  }
  for (size_t c = 0; c < names.size(); ++c)
  {
    bool numeric = true;
    std::vector<double> v(cells[c].size());
    for (size_t k = 0; k < cells[c].size() && numeric; ++k)
    {
      char* end = nullptr;
      v[k] = std::strtod(cells[c][k].c_str(), &end);
      numeric = end && end != cells[c][k].c_str() && *end == '\0';
    }
    if (numeric)
    {
      vtkNew<vtkDoubleArray> a;
      a->SetName(names[c].c_str());
      a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
      for (size_t k = 0; k < v.size(); ++k)
      {
        a->SetValue(static_cast<vtkIdType>(k), v[k]);
      }
      table->AddColumn(a);
    }
    else
    {
      vtkNew<vtkStringArray> a;
      a->SetName(names[c].c_str());
      for (const auto& s : cells[c])
      {
        a->InsertNextValue(s);
      }
      table->AddColumn(a);
    }
  }
  return table;
}

// A snapshot; with `only`, just those point arrays (the others are not even decompressed).
// A run on several ranks wrote each snapshot in pieces: a .pvtp index and one .vtp per rank, read
// as one, or, as `piece` of `pieces` (ParaView on ranks), this piece's share of the files: VTK's
// parallel reader hands each piece a contiguous run of them (a one-file snapshot is piece 0's).
// A file XmlProblem finds fault with gives an empty polydata and the problem.
vtkSmartPointer<vtkPolyData> ReadVTP(const std::string& path, std::string& problem,
  const std::vector<const char*>& only = {}, int piece = 0, int pieces = 1)
{
  problem = XmlProblem(path);
  if (!problem.empty())
  {
    return vtkSmartPointer<vtkPolyData>::New();
  }
  const bool index = path.size() > 5 && path.compare(path.size() - 5, 5, ".pvtp") == 0;
  vtkSmartPointer<vtkXMLReader> reader;
  if (index)
  {
    reader = vtkSmartPointer<vtkXMLPPolyDataReader>::New();
  }
  else
  {
    reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  }
  reader->SetFileName(path.c_str());
  if (!only.empty())
  {
    reader->UpdateInformation();
    reader->GetPointDataArraySelection()->DisableAllArrays();
    for (const char* name : only)
    {
      reader->GetPointDataArraySelection()->EnableArray(name);
    }
  }
  reader->UpdatePiece(piece, pieces, 0);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->ShallowCopy(reader->GetOutputDataObject(0));
  return pd;
}

// The paper's compaction curve from history.csv: the rows of the squeeze and the hold (a fill
// has no plate pressure: it would draw a vertical line at P = 0), pressures in MPa.
vtkSmartPointer<vtkTable> Compaction(vtkTable* history)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  auto* phase = history ? vtkStringArray::SafeDownCast(history->GetColumnByName("phase")) : nullptr;
  if (!phase)
  {
    return table;
  }
  struct Column
  {
    const char* from;
    const char* to;
    double scale;
  };
  const Column columns[] = { { "plate_pressure_Pa", "plate_pressure_MPa", 1e-6 },
    { "void_fraction", "void_fraction", 1.0 }, { "bottom_pressure_Pa", "bottom_pressure_MPa", 1e-6 },
    { "side_pressure_Pa", "side_pressure_MPa", 1e-6 }, { "plate_z_m", "plate_z_mm", 1e3 },
    { "time_s", "time_s", 1.0 } };
  vtkNew<vtkStringArray> phases;
  phases->SetName("phase");
  for (const Column& c : columns)
  {
    auto* from = vtkDataArray::SafeDownCast(history->GetColumnByName(c.from));
    if (!from)
    {
      continue;
    }
    vtkNew<vtkDoubleArray> to;
    to->SetName(c.to);
    for (vtkIdType r = 0; r < from->GetNumberOfTuples(); ++r)
    {
      const std::string p = phase->GetValue(r);
      if (p == "squeeze" || p == "hold")
      {
        to->InsertNextValue(c.scale * from->GetComponent(r, 0));
        if (table->GetNumberOfColumns() == 0)
        {
          phases->InsertNextValue(p);
        }
      }
    }
    table->AddColumn(to);
  }
  table->AddColumn(phases);
  return table;
}

// run.json parsed into `root`; false, with what is wrong in `problem`, for a file that is not a
// JSON object (jsoncpp throws for one nested deeper than its 1000 levels).
bool ParseRunJson(const std::string& path, Json::Value& root, std::string& problem)
{
  if (!IsRegularFile(path))
  {
    problem = "'" + path + "' is not a regular file";
    return false;
  }
  std::ifstream in(path);
  Json::CharReaderBuilder builder;
  std::string errors;
  try
  {
    if (Json::parseFromStream(builder, in, &root, &errors) && root.isObject())
    {
      return true;
    }
  }
  catch (const std::exception& e)
  {
    errors = e.what();
  }
  problem = "'" + path + "' is not a JSON object" + (errors.empty() ? "" : ": " + errors);
  return false;
}

// The file names and pattern volume run.json gives, each checked for its type (what the solver
// writes); what is wrong, naming the key, or empty.
std::string RunJsonProblem(const Json::Value& root, std::string names[3], double& patternVolume)
{
  const Json::Value& outputs = root["outputs"];
  if (!outputs.isNull() && !outputs.isObject())
  {
    return "outputs is not an object of file names";
  }
  const char* keys[3] = { "particles", "walls", "history" };
  for (int k = 0; k < 3 && outputs.isObject(); ++k)
  {
    if (!outputs.isMember(keys[k]))
    {
      continue;
    }
    const Json::Value& v = outputs[keys[k]];
    if (!v.isString() || v.asString().empty())
    {
      return std::string("outputs.") + keys[k] + " is not a file name";
    }
    names[k] = v.asString();
  }
  const Json::Value& patterns = root["patterns"];
  if (!patterns.isNull() && !patterns.isArray())
  {
    return "patterns is not a list";
  }
  patternVolume = 0;
  for (Json::ArrayIndex k = 0; k < patterns.size(); ++k)
  {
    const std::string key = "patterns[" + std::to_string(k) + "]";
    if (!patterns[k].isObject())
    {
      return key + " is not an object";
    }
    const Json::Value& v = patterns[k]["volume_m3"];
    if (v.isNull())
    {
      continue;
    }
    if (!v.isNumeric() || !std::isfinite(v.asDouble()) || v.asDouble() < 0)
    {
      return key + ".volume_m3 is not a volume in m^3";
    }
    patternVolume += v.asDouble();
  }
  return "";
}

void SetScalar(vtkFieldData* fd, const char* name, double v)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(v);
  fd->AddArray(a);
}
}

struct vtkGreenSandRunReader::Internals
{
  std::string Dir;
  Series Particles, Walls;
  vtkSmartPointer<vtkTable> History;
  // id -> layer at the end of the fill, read once from that snapshot (empty: not read yet).
  std::unordered_map<vtkIdType, int> LayerOfId;
  bool LayersRead = false;
  // The snapshot the particles and the walls were last read at, as each output asked (-2: none).
  int Produced[2] = { -2, -2 };

  // The time of the fill's last history row (the layers are fixed then), NaN without one.
  double FillEnd() const
  {
    if (!std::isnan(this->FillEndS))
    {
      return this->FillEndS;
    }
    auto* time = this->History ? vtkDoubleArray::SafeDownCast(this->History->GetColumnByName("time_s")) : nullptr;
    auto* phase = this->History ? vtkStringArray::SafeDownCast(this->History->GetColumnByName("phase")) : nullptr;
    double end = std::numeric_limits<double>::quiet_NaN();
    for (vtkIdType k = 0; time && phase && k < time->GetNumberOfTuples(); ++k)
    {
      if (phase->GetValue(k) == "fill")
      {
        end = time->GetValue(k);
      }
    }
    return end;
  }

  // The outputs written during the fill have layer -1 (the layers do not exist yet): they get
  // each element's layer of the end of the fill, by id, so the colours follow the elements.
  void LayersBeforeTheyExist(vtkPolyData* particles)
  {
    auto* layer = vtkDataArray::SafeDownCast(particles->GetPointData()->GetArray("layer"));
    vtkDataArray* id = particles->GetPointData()->GetArray("id");
    if (!layer || !id || layer->GetNumberOfTuples() == 0 || layer->GetRange(0)[1] >= 0)
    {
      return;
    }
    if (!this->LayersRead)
    {
      this->LayersRead = true;
      const double end = this->FillEnd();
      const int at = std::isnan(end) ? -1 : this->Particles.IndexAtOrAfter(end);
      if (at >= 0)
      {
        std::string problem; // a damaged snapshot: the fill's outputs keep layer -1
        vtkSmartPointer<vtkPolyData> settled = ReadVTP(this->Particles.Files[at], problem, { "id", "layer" });
        vtkDataArray* sid = settled->GetPointData()->GetArray("id");
        vtkDataArray* sl = settled->GetPointData()->GetArray("layer");
        for (vtkIdType k = 0; sid && sl && k < sid->GetNumberOfTuples(); ++k)
        {
          this->LayerOfId[static_cast<vtkIdType>(sid->GetComponent(k, 0))] =
            static_cast<int>(sl->GetComponent(k, 0));
        }
      }
    }
    if (this->LayerOfId.empty())
    {
      return;
    }
    vtkNew<vtkIntArray> mapped;
    mapped->SetName("layer");
    mapped->SetNumberOfTuples(layer->GetNumberOfTuples());
    for (vtkIdType k = 0; k < layer->GetNumberOfTuples(); ++k)
    {
      auto it = this->LayerOfId.find(static_cast<vtkIdType>(id->GetComponent(k, 0)));
      mapped->SetValue(k, it == this->LayerOfId.end() ? -1 : it->second);
    }
    particles->GetPointData()->AddArray(mapped); // replaces the -1s of the file
  }
  double FlaskRadius = std::numeric_limits<double>::quiet_NaN();
  double FlaskHeight = std::numeric_limits<double>::quiet_NaN();
  double FlaskWidth = std::numeric_limits<double>::quiet_NaN(); // a box flask's, along x
  double FlaskDepth = std::numeric_limits<double>::quiet_NaN(); // along y
  double PatternVolume = 0;                                     // m^3 of the patterns in it
  double FillEndS = std::numeric_limits<double>::quiet_NaN();   // run.json's fill phase's end

  // plate_z_m at time t, linear in history.csv's time_s (NaN without a history).
  double PlateZ(double t) const
  {
    auto* time = this->History ? vtkDoubleArray::SafeDownCast(this->History->GetColumnByName("time_s")) : nullptr;
    auto* z = this->History ? vtkDoubleArray::SafeDownCast(this->History->GetColumnByName("plate_z_m")) : nullptr;
    const vtkIdType n = time && z ? time->GetNumberOfTuples() : 0;
    if (n == 0)
    {
      return std::numeric_limits<double>::quiet_NaN();
    }
    if (t <= time->GetValue(0))
    {
      return z->GetValue(0);
    }
    for (vtkIdType k = 1; k < n; ++k)
    {
      const double t0 = time->GetValue(k - 1), t1 = time->GetValue(k);
      if (t <= t1)
      {
        const double w = t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
        return z->GetValue(k - 1) + w * (z->GetValue(k) - z->GetValue(k - 1));
      }
    }
    return z->GetValue(n - 1);
  }
};

vtkGreenSandRunReader::vtkGreenSandRunReader()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(4);
}

vtkGreenSandRunReader::~vtkGreenSandRunReader()
{
  this->SetFileName(nullptr);
}

int vtkGreenSandRunReader::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port < 2 ? "vtkPolyData" : "vtkTable");
  return 1;
}

int vtkGreenSandRunReader::CanReadFile(const char* fname)
{
  if (!fname || !IsRegularFile(fname))
  {
    return 0;
  }
  const std::string dir = vtksys::SystemTools::GetFilenamePath(fname);
  Json::Value root;
  std::string problem;
  if (!ParseRunJson(fname, root, problem))
  {
    // A damaged run.json of a run is still this reader's: RequestInformation says what is wrong.
    return vtksys::SystemTools::GetFilenameName(fname) == "run.json" &&
        vtksys::SystemTools::FileExists(dir + "/particles.pvd", true)
      ? 1
      : 0;
  }
  return (root.isMember("outputs") ||
           vtksys::SystemTools::FileExists(dir + "/particles.pvd", true))
    ? 1
    : 0;
}

int vtkGreenSandRunReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  Internals& I = *this->Internal;
  I = Internals();
  if (!this->FileName || !vtksys::SystemTools::FileExists(this->FileName, true))
  {
    vtkErrorMacro("Cannot open run file '" << (this->FileName ? this->FileName : "") << "'.");
    return 0;
  }
  I.Dir = vtksys::SystemTools::GetFilenamePath(vtksys::SystemTools::CollapseFullPath(this->FileName));
  Json::Value root;
  std::string problem;
  if (!ParseRunJson(this->FileName, root, problem))
  {
    vtkErrorMacro(<< problem);
    return 0;
  }
  std::string files[3] = { "particles.pvd", "walls.pvd", "history.csv" };
  problem = RunJsonProblem(root, files, I.PatternVolume);
  if (!problem.empty())
  {
    vtkErrorMacro("'" << this->FileName << "': " << problem);
    return 0;
  }
  const std::string &particles = files[0], &walls = files[1], &history = files[2];
  for (const Json::Value& phase : root["phases"]) // a run's phases, as far as it got
  {
    if (phase.isObject() && phase["type"].isString() && phase["type"].asString() == "fill" &&
      phase["end_s"].isNumeric())
    {
      I.FillEndS = phase["end_s"].asDouble();
    }
  }
  const Json::Value& flask = root["flask"];
  if (flask.isObject())
  {
    if (flask["radius_m"].isNumeric())
    {
      I.FlaskRadius = flask["radius_m"].asDouble();
    }
    if (flask["height_m"].isNumeric())
    {
      I.FlaskHeight = flask["height_m"].asDouble();
    }
    if (flask["width_m"].isNumeric() && flask["depth_m"].isNumeric())
    {
      I.FlaskWidth = flask["width_m"].asDouble();
      I.FlaskDepth = flask["depth_m"].asDouble();
    }
  }
  problem = ReadPVD(I.Dir + "/" + particles, I.Particles);
  if (!problem.empty())
  {
    vtkErrorMacro("Cannot read the particle series: " << problem << ".");
    return 0;
  }
  // Optional: a run may write no walls, and a history only once it has sampled.
  const std::string wallsPath = I.Dir + "/" + walls;
  problem = ReadPVD(wallsPath, I.Walls);
  if (!problem.empty() && vtksys::SystemTools::FileExists(wallsPath))
  {
    vtkWarningMacro("The walls are left out: " << problem << ".");
  }
  problem.clear();
  I.History = ReadCSV(I.Dir + "/" + history, problem);
  if (!problem.empty())
  {
    vtkWarningMacro("The history is left out: " << problem << ".");
  }

  const std::vector<double>& t = I.Particles.Times;
  for (int port = 0; port < 4; ++port)
  {
    // On ranks each reads its piece of the particles; the walls and tables are the first rank's.
    vtkInformation* outInfo = outputVector->GetInformationObject(port);
    outInfo->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  }
  const double fillEnd = I.FillEnd();
  for (int port = 0; port < 2 && !t.empty(); ++port) // particles and walls; the tables are whole
  {
    vtkInformation* outInfo = outputVector->GetInformationObject(port);
    if (std::isnan(fillEnd))
    {
      outInfo->Remove(FILL_END_TIME());
    }
    else
    {
      outInfo->Set(FILL_END_TIME(), fillEnd);
    }
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), t.data(), static_cast<int>(t.size()));
    const double range[2] = { t.front(), t.back() };
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  return 1;
}

int vtkGreenSandRunReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  Internals& I = *this->Internal;
  // The time asked: of the output that asks for another snapshot than it was last given, else
  // of the particles. ParaView may update one output alone (the walls, with the particles
  // hidden): the other's request is then an old one.
  const auto snapshot = [&I](double time) {
    return I.Particles.Times.empty() ? I.Walls.Index(time) : I.Particles.Index(time);
  };
  double t = I.Particles.Times.empty() ? 0.0 : I.Particles.Times.front();
  bool asked = false;
  for (int port = 0; port < 2; ++port)
  {
    vtkInformation* outInfo = outputVector->GetInformationObject(port);
    if (!outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    {
      continue;
    }
    const double time = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    const bool renewed = snapshot(time) != I.Produced[port];
    if (!asked || renewed)
    {
      t = time;
      asked = true;
    }
    if (renewed)
    {
      break;
    }
  }
  I.Produced[0] = I.Produced[1] = snapshot(t);
  const int ip = I.Particles.Index(t);
  const int iw = I.Walls.Index(t);
  const double actual = ip >= 0 ? I.Particles.Times[ip] : t;
  // The piece each output is asked for (ParaView on ranks asks each rank for its own; alone, the
  // one piece), and of how many the particles' is.
  int piece[4];
  for (int port = 0; port < 4; ++port)
  {
    vtkInformation* outInfo = outputVector->GetInformationObject(port);
    piece[port] = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
      ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
      : 0;
  }
  vtkInformation* particlesInfo = outputVector->GetInformationObject(0);
  const int pieces = particlesInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    ? std::max(1, particlesInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()))
    : 1;

  std::string problem;
  auto particles = ip >= 0 ? ReadVTP(I.Particles.Files[ip], problem, {}, piece[0], pieces)
                           : vtkSmartPointer<vtkPolyData>::New();
  if (!problem.empty())
  {
    vtkErrorMacro("Cannot read the snapshot at t = " << actual << " s: " << problem << ".");
    greensand::EmptyStep(vtkPolyData::GetData(outputVector, 1));
    return greensand::EmptyStep(vtkPolyData::GetData(outputVector, 0));
  }
  auto walls = iw >= 0 ? ReadVTP(I.Walls.Files[iw], problem) : vtkSmartPointer<vtkPolyData>::New();
  if (!problem.empty())
  {
    vtkWarningMacro("The walls at t = " << actual << " s are left out: " << problem << ".");
  }
  if (piece[1] > 0)
  {
    // The walls are drawn and their loads counted once: the other pieces keep their field data
    // (the plate's height, the loads) for the filters that read it.
    auto fieldsOnly = vtkSmartPointer<vtkPolyData>::New();
    fieldsOnly->GetFieldData()->ShallowCopy(walls->GetFieldData());
    walls = fieldsOnly;
  }
  if (this->LayersDuringFill)
  {
    I.LayersBeforeTheyExist(particles);
  }
  // Shown coloured by layer (ParaView colours by the active scalars).
  particles->GetPointData()->SetActiveScalars("layer");

  vtkFieldData* fd = particles->GetFieldData();
  SetScalar(fd, "time_s", actual);
  if (iw >= 0)
  {
    // Where the walls of this time are: Mold Hardness given the particles alone reads them.
    vtkNew<vtkStringArray> wallsFile;
    wallsFile->SetName("walls_file");
    wallsFile->InsertNextValue(I.Walls.Files[iw]);
    fd->AddArray(wallsFile);
  }
  if (!std::isnan(I.FlaskRadius))
  {
    SetScalar(fd, "flask_radius_m", I.FlaskRadius);
    if (!walls->GetFieldData()->GetArray("flask_radius_m"))
    {
      SetScalar(walls->GetFieldData(), "flask_radius_m", I.FlaskRadius);
    }
  }
  if (!std::isnan(I.FlaskHeight))
  {
    SetScalar(fd, "flask_height_m", I.FlaskHeight);
  }
  if (!std::isnan(I.FlaskWidth))
  {
    SetScalar(fd, "flask_width_m", I.FlaskWidth);
    SetScalar(fd, "flask_depth_m", I.FlaskDepth);
  }
  if (I.PatternVolume > 0)
  {
    SetScalar(fd, "pattern_volume_m3", I.PatternVolume);
  }
  double plate = std::numeric_limits<double>::quiet_NaN();
  if (vtkDataArray* wz = walls->GetFieldData()->GetArray("plate_z_m"))
  {
    plate = wz->GetNumberOfTuples() ? wz->GetComponent(0, 0) : plate;
  }
  if (std::isnan(plate))
  {
    plate = I.PlateZ(actual);
  }
  if (!std::isnan(plate))
  {
    SetScalar(fd, "plate_z_m", plate);
  }

  vtkPolyData* out[2] = { vtkPolyData::GetData(outputVector, 0), vtkPolyData::GetData(outputVector, 1) };
  out[0]->ShallowCopy(particles);
  out[1]->ShallowCopy(walls);
  for (vtkPolyData* o : out)
  {
    o->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), actual);
  }
  if (I.History) // the tables are the first piece's (the others append no rows)
  {
    if (piece[2] == 0)
    {
      vtkTable::GetData(outputVector, 2)->ShallowCopy(I.History);
    }
    if (piece[3] == 0)
    {
      vtkTable::GetData(outputVector, 3)->ShallowCopy(Compaction(I.History));
    }
  }
  return 1;
}

void vtkGreenSandRunReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "LayersDuringFill: " << this->LayersDuringFill << "\n";
}
