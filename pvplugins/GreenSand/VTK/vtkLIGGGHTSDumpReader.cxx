#include "vtkLIGGGHTSDumpReader.h"

#include "GreenSandUtilities.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTypeInt64Array.h"
#include <vtksys/Directory.hxx>
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkLIGGGHTSDumpReader);

namespace
{
struct Snapshot
{
  std::string File;
  std::streamoff Offset = 0; // of its "ITEM: TIMESTEP" line
  long long Line = 0;        // that line's number (1-based), for messages
  long long Step = 0;
  long long Atoms = -1; // ITEM: NUMBER OF ATOMS (-1: none given)
  double Time = std::numeric_limits<double>::quiet_NaN(); // ITEM: TIME, when present
  bool TimeIsStep = false; // no TIME and no TimeStepSize: its time is the step number
};

bool StartsWith(const std::string& s, const char* p)
{
  return s.compare(0, std::char_traits<char>::length(p), p) == 0;
}

// A whole line that is one integer (surrounding blanks allowed), or false.
bool ParseInteger(const std::string& line, long long& value)
{
  const std::string t = greensand::Trim(line);
  if (t.empty())
  {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  value = std::strtoll(t.c_str(), &end, 10);
  return errno == 0 && *end == '\0';
}

// Index the snapshots of one file: seek positions, step numbers, times and atom counts; atom lines
// skipped. Returns an empty string, or what is wrong with the file, naming the line: a count of
// atoms that is not a non-negative integer, or more atoms than the rest of the file can hold (each
// atom line takes at least two bytes), which a damaged file would otherwise turn into a huge
// allocation or an endless skip.
std::string ScanFile(const std::string& path, std::vector<Snapshot>& out)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return "cannot be opened";
  }
  const long long bytes = static_cast<long long>(vtksys::SystemTools::FileLength(path));
  std::string line;
  long long lineNo = 0;
  Snapshot cur;
  bool open = false;
  bool atoms = false; // the current snapshot's atom lines are behind us
  // LAMMPS writes ITEM: UNITS / ITEM: TIME *before* ITEM: TIMESTEP (dump_modify time yes);
  // a TIME seen after a snapshot's atoms belongs to the next snapshot.
  double pendingTime = std::numeric_limits<double>::quiet_NaN();
  auto next = [&] {
    if (!std::getline(in, line))
    {
      return false;
    }
    ++lineNo;
    return true;
  };
  while (true)
  {
    const std::streamoff pos = in.tellg();
    if (!next())
    {
      break;
    }
    if (StartsWith(line, "ITEM: TIMESTEP"))
    {
      if (open)
      {
        out.push_back(cur);
      }
      cur = Snapshot();
      cur.File = path;
      cur.Offset = pos;
      cur.Line = lineNo;
      cur.Time = pendingTime;
      pendingTime = std::numeric_limits<double>::quiet_NaN();
      open = true;
      atoms = false;
      if (next() && !ParseInteger(line, cur.Step))
      {
        return "line " + std::to_string(lineNo) + ": TIMESTEP '" + line + "' is not an integer";
      }
    }
    else if (StartsWith(line, "ITEM: TIME"))
    {
      if (next())
      {
        (open && !atoms ? cur.Time : pendingTime) = std::atof(line.c_str());
      }
    }
    else if (StartsWith(line, "ITEM: NUMBER OF ATOMS"))
    {
      long long n = 0;
      if (!next() || !ParseInteger(line, n) || n < 0)
      {
        return "line " + std::to_string(lineNo) + ": NUMBER OF ATOMS '" + line +
          "' is not a count of atoms (a non-negative integer)";
      }
      const long long left = bytes - static_cast<long long>(in.tellg());
      if (n > left / 2)
      {
        return "line " + std::to_string(lineNo) + ": NUMBER OF ATOMS " + std::to_string(n) +
          " is more than the " + std::to_string(left) + " bytes left in the file can hold";
      }
      cur.Atoms = n;
      // Skip the box (4 lines) to the ATOMS header, then the atom lines without parsing them.
      for (int k = 0; k < 5 && next(); ++k)
      {
        if (StartsWith(line, "ITEM: ATOMS"))
        {
          break;
        }
      }
      for (long long k = 0; k < n && in.ignore(std::numeric_limits<std::streamsize>::max(), '\n'); ++k)
      {
        ++lineNo;
      }
      atoms = true;
    }
  }
  if (open)
  {
    out.push_back(cur);
  }
  return "";
}

// Files named like `path` with another number in place of its last run of digits, in
// numerical order (dump.1000.liggghts -> dump.0.liggghts, dump.500.liggghts, ...).
std::vector<std::string> SeriesOf(const std::string& path)
{
  const std::string dir = vtksys::SystemTools::GetFilenamePath(path);
  const std::string name = vtksys::SystemTools::GetFilenameName(path);
  const size_t end = name.find_last_of("0123456789");
  if (end == std::string::npos)
  {
    return { path };
  }
  size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(name[begin - 1])))
  {
    --begin;
  }
  const std::string prefix = name.substr(0, begin), suffix = name.substr(end + 1);
  vtksys::Directory d;
  if (!d.Load(dir.empty() ? "." : dir))
  {
    return { path };
  }
  std::vector<std::pair<long long, std::string>> found;
  for (unsigned long k = 0; k < d.GetNumberOfFiles(); ++k)
  {
    const std::string f = d.GetFile(k);
    if (f.size() <= prefix.size() + suffix.size() || f.compare(0, prefix.size(), prefix) != 0 ||
      f.compare(f.size() - suffix.size(), suffix.size(), suffix) != 0)
    {
      continue;
    }
    const std::string mid = f.substr(prefix.size(), f.size() - prefix.size() - suffix.size());
    if (std::all_of(mid.begin(), mid.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
    {
      found.emplace_back(std::atoll(mid.c_str()), (dir.empty() ? f : dir + "/" + f));
    }
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> files;
  for (const auto& e : found)
  {
    files.push_back(e.second);
  }
  return files.empty() ? std::vector<std::string>{ path } : files;
}

// Readable names for the usual x/y/z column triples of LIGGGHTS and LAMMPS.
std::string VectorName(const std::string& prefix)
{
  static const std::map<std::string, std::string> names = { { "v", "velocity" },
    { "f", "force" }, { "omega", "angular_velocity" }, { "tq", "torque" },
    { "angmom", "angular_momentum" }, { "mu", "dipole" } };
  auto it = names.find(prefix);
  return it == names.end() ? prefix : it->second;
}
}

struct vtkLIGGGHTSDumpReader::Internals
{
  std::vector<Snapshot> Snapshots;
  std::vector<double> Times;
};

vtkLIGGGHTSDumpReader::vtkLIGGGHTSDumpReader()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(0);
}

vtkLIGGGHTSDumpReader::~vtkLIGGGHTSDumpReader()
{
  this->SetFileName(nullptr);
}

int vtkLIGGGHTSDumpReader::GetNumberOfSnapshots() const
{
  return static_cast<int>(this->Internal->Snapshots.size());
}

int vtkLIGGGHTSDumpReader::CanReadFile(const char* fname)
{
  std::ifstream in(fname ? fname : "");
  std::string line;
  while (in && std::getline(in, line))
  {
    if (!greensand::Trim(line).empty())
    {
      // LIGGGHTS starts with TIMESTEP; LAMMPS may put UNITS or TIME first.
      return StartsWith(line, "ITEM: TIMESTEP") || StartsWith(line, "ITEM: TIME") ||
          StartsWith(line, "ITEM: UNITS")
        ? 1
        : 0;
    }
  }
  return 0;
}

int vtkLIGGGHTSDumpReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  Internals& I = *this->Internal;
  I.Snapshots.clear();
  I.Times.clear();
  if (!this->FileName || !vtksys::SystemTools::FileExists(this->FileName, true))
  {
    vtkErrorMacro("Cannot open dump file '" << (this->FileName ? this->FileName : "") << "'.");
    return 0;
  }
  const std::vector<std::string> files =
    this->ReadSeries ? SeriesOf(this->FileName) : std::vector<std::string>{ this->FileName };
  // A damaged file of a series is left out with a warning, so that it does not take the series
  // down; a single damaged file is an error.
  for (const auto& f : files)
  {
    std::vector<Snapshot> found;
    const std::string problem = ScanFile(f, found);
    if (problem.empty())
    {
      I.Snapshots.insert(I.Snapshots.end(), found.begin(), found.end());
    }
    else if (files.size() > 1)
    {
      vtkWarningMacro("Dump file '" << f << "' is left out of the series: " << problem << ".");
    }
    else
    {
      vtkErrorMacro("Dump file '" << f << "': " << problem << ".");
      return 0;
    }
  }
  if (I.Snapshots.empty())
  {
    vtkErrorMacro("No 'ITEM: TIMESTEP' snapshot in '" << this->FileName << "'.");
    return 0;
  }
  // Order by time (files of a series may be listed in any order); the time of a snapshot
  // is its TIME item, else step x dt, else the step number.
  for (auto& s : I.Snapshots)
  {
    if (std::isnan(s.Time))
    {
      s.TimeIsStep = !(this->TimeStepSize > 0);
      s.Time = s.TimeIsStep ? static_cast<double>(s.Step) : s.Step * this->TimeStepSize;
    }
  }
  std::stable_sort(I.Snapshots.begin(), I.Snapshots.end(),
    [](const Snapshot& a, const Snapshot& b) { return a.Time < b.Time; });
  for (const auto& s : I.Snapshots)
  {
    I.Times.push_back(s.Time);
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), I.Times.data(),
    static_cast<int>(I.Times.size()));
  const double range[2] = { I.Times.front(), I.Times.back() };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  return 1;
}

int vtkLIGGGHTSDumpReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  Internals& I = *this->Internal;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  if (I.Snapshots.empty())
  {
    return 0;
  }
  size_t index = 0;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    const double t = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    const double eps = 1e-12 * std::max(1.0, std::fabs(t));
    auto it = std::upper_bound(I.Times.begin(), I.Times.end(), t + eps);
    index = it == I.Times.begin() ? 0 : static_cast<size_t>(it - I.Times.begin()) - 1;
  }
  const Snapshot& snap = I.Snapshots[index];

  std::ifstream in(snap.File, std::ios::binary);
  in.seekg(snap.Offset);
  std::string line;
  long long lineNo = snap.Line - 1;
  const long long n0 = snap.Atoms;
  double box[6] = { 0, 0, 0, 0, 0, 0 };
  std::vector<std::string> columns;
  while (std::getline(in, line))
  {
    ++lineNo;
    if (StartsWith(line, "ITEM: BOX BOUNDS"))
    {
      for (int a = 0; a < 3 && std::getline(in, line); ++a)
      {
        ++lineNo;
        std::istringstream ss(line); // triclinic boxes carry a third (tilt) value: ignored
        ss >> box[2 * a] >> box[2 * a + 1];
      }
    }
    else if (StartsWith(line, "ITEM: ATOMS"))
    {
      std::istringstream ss(line.substr(11));
      std::string c;
      while (ss >> c)
      {
        columns.push_back(c);
      }
      break;
    }
  }
  const int nc = static_cast<int>(columns.size());
  const std::string where = "Dump file '" + snap.File + "', snapshot at step " + std::to_string(snap.Step);
  if (n0 < 0)
  {
    vtkErrorMacro(<< where << " (line " << snap.Line << ") has no 'ITEM: NUMBER OF ATOMS'.");
    return greensand::EmptyStep(output);
  }
  if (nc == 0)
  {
    vtkErrorMacro(<< where << " (line " << snap.Line << ") has no 'ITEM: ATOMS' header.");
    return greensand::EmptyStep(output);
  }
  long long n = n0;
  // Each value takes at least two bytes ("0 "): a count the file cannot hold is refused before
  // the table is allocated.
  const long long left = static_cast<long long>(vtksys::SystemTools::FileLength(snap.File)) -
    static_cast<long long>(in.tellg());
  if (n > 0 && n > left / (2LL * nc))
  {
    vtkErrorMacro(<< where << ": " << n << " atoms of " << nc << " columns do not fit in the "
                  << left << " bytes left in the file.");
    return greensand::EmptyStep(output);
  }

  // Read the whole table as doubles first: every LIGGGHTS column is numeric. A value that is not a
  // number (or a row that ends early) is an error naming its line and column, not a silent 0.
  std::vector<double> v(static_cast<size_t>(n) * nc);
  long long rows = 0;
  for (; rows < n && std::getline(in, line); ++rows)
  {
    ++lineNo;
    const char* p = line.c_str();
    for (int c = 0; c < nc; ++c)
    {
      char* end = nullptr;
      v[rows * nc + c] = std::strtod(p, &end);
      if (end == p)
      {
        std::istringstream rest(p);
        std::string token;
        rest >> token;
        vtkErrorMacro(<< where << ", line " << lineNo << ": column '" << columns[c] << "' "
                      << (token.empty() ? std::string("is missing")
                                        : "is not a number: '" + token + "'")
                      << ".");
        return greensand::EmptyStep(output);
      }
      p = end;
    }
  }
  if (rows < n)
  {
    vtkWarningMacro(<< where << " ends after " << rows << " of " << n << " atoms.");
    n = rows;
  }
  std::map<std::string, int> col;
  for (int c = 0; c < nc; ++c)
  {
    col[columns[c]] = c;
  }
  auto has = [&](const std::string& s) { return col.count(s) > 0; };
  std::vector<bool> used(nc, false);

  // Points: unwrapped, then wrapped, then scaled coordinates.
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  const char* sets[][3] = { { "xu", "yu", "zu" }, { "x", "y", "z" }, { "xs", "ys", "zs" },
    { "xsu", "ysu", "zsu" } };
  int chosen = -1;
  for (int s = 0; s < 4 && chosen < 0; ++s)
  {
    if (has(sets[s][0]) && has(sets[s][1]) && has(sets[s][2]))
    {
      chosen = s;
    }
  }
  if (chosen < 0)
  {
    vtkErrorMacro("No x y z (or xu/xs) columns in the dump: " << line);
    return greensand::EmptyStep(output);
  }
  const int cx[3] = { col[sets[chosen][0]], col[sets[chosen][1]], col[sets[chosen][2]] };
  const bool scaled = chosen >= 2;
  for (long long i = 0; i < n; ++i)
  {
    double p[3];
    for (int a = 0; a < 3; ++a)
    {
      p[a] = v[i * nc + cx[a]];
      if (scaled)
      {
        p[a] = box[2 * a] + p[a] * (box[2 * a + 1] - box[2 * a]);
      }
    }
    points->SetPoint(i, p);
  }
  for (int a = 0; a < 3; ++a)
  {
    used[cx[a]] = true;
  }
  output->SetPoints(points);
  vtkNew<vtkCellArray> verts; // one vertex per particle so ParaView draws them
  for (long long i = 0; i < n; ++i)
  {
    const vtkIdType id = i;
    verts->InsertNextCell(1, &id);
  }
  output->SetVerts(verts);
  vtkPointData* pd = output->GetPointData();

  // Vectors: prefix + x/y/z and name[1..3].
  for (int c = 0; c < nc; ++c)
  {
    if (used[c])
    {
      continue;
    }
    const std::string& name = columns[c];
    std::string prefix, a, b;
    if (name.size() > 1 && name.back() == 'x')
    {
      prefix = name.substr(0, name.size() - 1);
      a = prefix + "y";
      b = prefix + "z";
    }
    else if (name.size() > 3 && name.compare(name.size() - 3, 3, "[1]") == 0)
    {
      prefix = name.substr(0, name.size() - 3);
      a = prefix + "[2]";
      b = prefix + "[3]";
    }
    if (prefix.empty() || !has(a) || !has(b))
    {
      continue;
    }
    const int cc[3] = { c, col[a], col[b] };
    vtkNew<vtkDoubleArray> arr;
    arr->SetName(VectorName(prefix).c_str());
    arr->SetNumberOfComponents(3);
    arr->SetNumberOfTuples(n);
    for (long long i = 0; i < n; ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        arr->SetTypedComponent(i, k, v[i * nc + cc[k]]);
      }
    }
    pd->AddArray(arr);
    for (int k : cc)
    {
      used[k] = true;
    }
  }
  // Scalars: ids as int64, integer types, the rest as doubles.
  for (int c = 0; c < nc; ++c)
  {
    if (used[c])
    {
      continue;
    }
    const std::string& name = columns[c];
    if (name == "id")
    {
      vtkNew<vtkTypeInt64Array> arr;
      arr->SetName("id");
      arr->SetNumberOfTuples(n);
      for (long long i = 0; i < n; ++i)
      {
        arr->SetValue(i, static_cast<long long>(std::llround(v[i * nc + c])));
      }
      pd->AddArray(arr);
    }
    else if (name == "type" || name == "mol" || name == "proc")
    {
      vtkNew<vtkIntArray> arr;
      arr->SetName(name.c_str());
      arr->SetNumberOfTuples(n);
      for (long long i = 0; i < n; ++i)
      {
        arr->SetValue(i, static_cast<int>(std::lround(v[i * nc + c])));
      }
      pd->AddArray(arr);
    }
    else
    {
      vtkNew<vtkDoubleArray> arr;
      arr->SetName(name.c_str());
      arr->SetNumberOfTuples(n);
      for (long long i = 0; i < n; ++i)
      {
        arr->SetValue(i, v[i * nc + c]);
      }
      pd->AddArray(arr);
    }
  }
  if (has("diameter") && !has("radius"))
  {
    const int c = col["diameter"];
    vtkNew<vtkDoubleArray> arr;
    arr->SetName("radius");
    arr->SetNumberOfTuples(n);
    for (long long i = 0; i < n; ++i)
    {
      arr->SetValue(i, 0.5 * v[i * nc + c]);
    }
    pd->AddArray(arr);
  }
  if (pd->GetArray("radius"))
  {
    pd->SetActiveScalars("radius");
  }

  vtkNew<vtkTypeInt64Array> step;
  step->SetName("timestep");
  step->InsertNextValue(snap.Step);
  output->GetFieldData()->AddArray(step);
  if (snap.TimeIsStep)
  {
    // Says that the pipeline's times are step numbers, not seconds (figures title them so).
    vtkNew<vtkIntArray> isStep;
    isStep->SetName("time_is_step");
    isStep->InsertNextValue(1);
    output->GetFieldData()->AddArray(isStep);
  }
  vtkNew<vtkDoubleArray> bounds;
  bounds->SetName("box_bounds");
  for (double b : box)
  {
    bounds->InsertNextValue(b);
  }
  output->GetFieldData()->AddArray(bounds);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), snap.Time);
  return 1;
}

void vtkLIGGGHTSDumpReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ReadSeries: " << this->ReadSeries << "\n";
  os << indent << "TimeStepSize: " << this->TimeStepSize << "\n";
}
