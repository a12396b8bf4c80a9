#include "output/output_vtk.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <cerrno>
#include <cstring>

#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPPolyDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "output/checkpoint.hpp"
#include "output/vtk_messages.hpp"
#include "step/simulation.hpp"

namespace gsdem {

namespace fs = std::filesystem;

namespace {
template <class T> constexpr int vtk_type_of();
template <> constexpr int vtk_type_of<double>() { return VTK_DOUBLE; }
template <> constexpr int vtk_type_of<int>() { return VTK_INT; }
template <> constexpr int vtk_type_of<std::int64_t>() { return VTK_TYPE_INT64; }

// A per-particle array of the contract that VTK reads straight from the solver's storage.
struct Wrapped {
  const char* name;
  int vtk_type;
  void* data;
  vtkIdType values;
  int components;
};
// The first n elements' values of v (a rank's own elements: its ghosts follow them).
template <class T>
Wrapped wrapped(const char* name, const std::vector<T>& v, int components, vtkIdType n) {
  return {name, vtk_type_of<T>(), const_cast<T*>(v.data()), n * components, components};
}
// All of them but `position` (the points) and `coordination` (computed for the output: a copy, put
// after them); particles_polydata makes them, update_particles_polydata re-points them.
std::vector<Wrapped> wrapped_point_data(const Particles& p, vtkIdType n) {
  return {wrapped("id", p.id, 1, n),
          wrapped("class", p.cls, 1, n),
          wrapped("radius", p.radius, 1, n),
          wrapped("core_radius", p.core_radius, 1, n),
          wrapped("velocity", p.vel, 3, n),
          wrapped("angular_velocity", p.omega, 3, n),
          wrapped("force", p.force, 3, n),
          wrapped("layer", p.layer, 1, n),
          wrapped("initial_position", p.initial_pos, 3, n)};
}

// save = 1: VTK must not free solver memory.
void point_to(vtkDataArray* a, const Wrapped& w) { a->SetVoidArray(w.data, w.values, 1); }

vtkSmartPointer<vtkDataArray> make_wrapped(const Wrapped& w) {
  vtkSmartPointer<vtkDataArray> a;
  a.TakeReference(vtkDataArray::CreateDataArray(w.vtk_type));
  a->SetName(w.name);
  a->SetNumberOfComponents(w.components);
  point_to(a, w);
  return a;
}

bool repoint(vtkDataArray* a, const Wrapped& w) {
  if (!a || a->GetDataType() != w.vtk_type || a->GetNumberOfComponents() != w.components) return false;
  point_to(a, w);
  return true;
}

void copy_coordination(vtkIntArray* a, const std::vector<int>& c, vtkIdType n) {
  a->SetNumberOfValues(n);
  std::copy(c.begin(), c.begin() + n, a->GetPointer(0));
}

void add_field(vtkFieldData* fd, const char* name, double value) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

// The sample's one-value field arrays, from the list history.csv's columns come from (and the
// phase): both channels carry them, for the writers and for the update_*_polydata of Catalyst.
using Fields = std::vector<std::pair<const char*, double>>;
Fields sample_fields(const Sample& s) {
  Fields f{{"TimeValue", s.time_s}, {"step", static_cast<double>(s.step)}};
  for (const auto& q : sample_quantities(s)) f.push_back(q);
  return f;
}

void add_sample_fields(vtkPolyData* pd, const Sample& s) {
  vtkFieldData* fd = pd->GetFieldData();
  for (const auto& [name, value] : sample_fields(s)) add_field(fd, name, value);
  auto phase = vtkSmartPointer<vtkStringArray>::New();
  phase->SetName("phase");
  phase->InsertNextValue(phase_name(s.phase));
  fd->AddArray(phase);
}
}  // namespace

vtkSmartPointer<vtkPolyData> particles_polydata(const Simulation& sim, const Sample& s) {
  const Particles& p = sim.particles();
  const vtkIdType n = sim.owned();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(make_wrapped(wrapped("position", p.pos, 3, n)));
  pd->SetPoints(points);
  // One vertex cell per element: connectivity 0..n-1, offsets 0..n.
  auto offsets = vtkSmartPointer<vtkTypeInt64Array>::New();
  auto conn = vtkSmartPointer<vtkTypeInt64Array>::New();
  offsets->SetNumberOfValues(n + 1);
  conn->SetNumberOfValues(n);
  for (vtkIdType i = 0; i <= n; ++i) offsets->SetValue(i, i);
  for (vtkIdType i = 0; i < n; ++i) conn->SetValue(i, i);
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  verts->SetData(offsets, conn);
  pd->SetVerts(verts);

  vtkPointData* d = pd->GetPointData();
  for (const Wrapped& w : wrapped_point_data(p, n)) d->AddArray(make_wrapped(w));
  auto coord = vtkSmartPointer<vtkIntArray>::New();
  coord->SetName("coordination");
  copy_coordination(coord, sim.coordination(), n);
  d->AddArray(coord);
  d->SetActiveScalars("layer");
  add_sample_fields(pd, s);
  return pd;
}

namespace {
constexpr int kWallSegments = 72;  // points per ring of a cylinder (a box's ring: its 4 corners)

// Sets a one-value field array made by add_field / add_sample_fields; false if it is not there.
bool set_field(vtkFieldData* fd, const char* name, double value) {
  auto* a = vtkDoubleArray::SafeDownCast(fd->GetAbstractArray(name));
  if (!a || a->GetNumberOfTuples() != 1) return false;
  a->SetValue(0, value);
  a->Modified();
  return true;
}

// Sets the one-value field arrays made by add_sample_fields; false if one is not there.
bool update_sample_fields(vtkFieldData* fd, const Sample& s) {
  auto* phase = vtkStringArray::SafeDownCast(fd->GetAbstractArray("phase"));
  if (!phase || phase->GetNumberOfValues() != 1) return false;
  for (const auto& [name, value] : sample_fields(s))
    if (!set_field(fd, name, value)) return false;
  phase->SetValue(0, phase_name(s.phase));
  phase->Modified();
  return true;
}
}  // namespace

bool update_particles_polydata(vtkPolyData* pd, const Simulation& sim, const Sample& s) {
  const Particles& p = sim.particles();
  const vtkIdType n = sim.owned();
  vtkPoints* points = pd->GetPoints();
  vtkPointData* d = pd->GetPointData();
  if (!points || points->GetNumberOfPoints() != n || pd->GetNumberOfVerts() != n) return false;
  if (!repoint(points->GetData(), wrapped("position", p.pos, 3, n))) return false;
  for (const Wrapped& w : wrapped_point_data(p, n))
    if (!repoint(d->GetArray(w.name), w)) return false;
  auto* coord = vtkIntArray::SafeDownCast(d->GetArray("coordination"));
  if (!coord || !update_sample_fields(pd->GetFieldData(), s)) return false;
  copy_coordination(coord, sim.coordination(), n);
  coord->Modified();
  points->Modified();
  pd->Modified();
  return true;
}

namespace {
// The walls' cells, in their order: the bottom, the side's quads, the plate (when present), then
// each present pattern's triangles. Each cell's role, its wall of the table (-1 for a triangle)
// and its pattern (-1 for the flask's and the plate's).
struct WallCell {
  WallRole role;
  int table_wall, pattern, triangle;
  double side_length_m = 0;  // a side's: its wall's length around the flask (the pressure's area per height)
};

std::vector<WallCell> wall_cells(const Simulation& sim, const std::vector<Eigen::Vector2d>& outline) {
  const WallTable& table = sim.walls();
  std::vector<WallCell> cells{{WallRole::kBottom, 0, -1, -1}};
  for (std::size_t k = 0; k < outline.size(); ++k) {
    // The side wall through the quad's middle: the cylinder, or the box's plane there.
    const Eigen::Vector2d mid = 0.5 * (outline[k] + outline[(k + 1) % outline.size()]);
    int best = -1;
    double nearest = INFINITY;
    for (int w = 0; w < table.size(); ++w) {
      const AnalyticWall& a = table.walls[w];
      if (a.role != WallRole::kSide) continue;
      const double off = std::abs(wall_contact(a, Eigen::Vector3d(mid.x(), mid.y(), 0), 0).delta);
      if (off < nearest) nearest = off, best = w;
    }
    // The cylinder is one wall all round; a box's side is its own.
    const double length = table.walls[best].shape == AnalyticWall::Shape::kCylinder
                              ? perimeter_m(sim.scene().flask)
                              : (outline[(k + 1) % outline.size()] - outline[k]).norm();
    cells.push_back({WallRole::kSide, best, -1, -1, length});
  }
  if (sim.plate().present) cells.push_back({WallRole::kPlate, table.plate, -1, -1});
  // The patterns whole, from the scene (a rank of several steps with its share of each).
  for (std::size_t m = 0; m < sim.meshes().size(); ++m)
    if (sim.meshes()[m].present)
      for (std::size_t t = 0; t < sim.scene().patterns[m].mesh.triangles.size(); ++t)
        cells.push_back({WallRole::kPattern, -1, static_cast<int>(m), static_cast<int>(t)});
  return cells;
}

// Each cell's pressure (Pa: its wall's load over its area, a side over the bed's height) and the
// elements touching it, from the last step's loads.
void wall_cell_loads(const Simulation& sim, const Sample& s, const std::vector<WallCell>& cells, vtkDoubleArray* pressure,
                     vtkIntArray* contacts) {
  std::array<double, kMaxAnalyticWalls> load_N;
  std::array<int, kMaxAnalyticWalls> touching;
  sim.analytic_wall_loads(load_N, touching);
  std::vector<double> triangle_N;
  std::vector<int> triangle_contacts;
  sim.triangle_loads(triangle_N, triangle_contacts);
  const Flask& f = sim.scene().flask;
  const double height = s.plate_z_m;
  pressure->SetNumberOfTuples(static_cast<vtkIdType>(cells.size()));
  contacts->SetNumberOfTuples(static_cast<vtkIdType>(cells.size()));
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const WallCell& w = cells[c];
    double area = 0, load = 0;
    int touch = 0;
    if (w.pattern >= 0) {
      const int first = sim.meshes()[w.pattern].first_triangle;
      area = triangle_area_m2(sim.scene().patterns[w.pattern].mesh, w.triangle);
      load = triangle_N[first + w.triangle];
      touch = triangle_contacts[first + w.triangle];
    } else {
      load = load_N[w.table_wall];
      touch = touching[w.table_wall];
      area = w.role == WallRole::kSide ? w.side_length_m * height : cross_section_m2(f);
    }
    pressure->SetValue(static_cast<vtkIdType>(c), area > 0 ? load / area : 0.0);
    contacts->SetValue(static_cast<vtkIdType>(c), touch);
  }
  pressure->Modified();
  contacts->Modified();
}

// The walls' points: the bottom ring, the top ring, the plate's ring (when present), each present
// pattern's vertices where the pattern is now.
void wall_points(const Simulation& sim, const std::vector<Eigen::Vector2d>& outline, vtkPoints* points) {
  points->Reset();
  for (double z : {0.0, sim.scene().flask.height_m})
    for (const Eigen::Vector2d& p : outline) points->InsertNextPoint(p.x(), p.y(), z);
  if (sim.plate().present)
    for (const Eigen::Vector2d& p : outline) points->InsertNextPoint(p.x(), p.y(), sim.plate().z_m);
  for (std::size_t k = 0; k < sim.meshes().size(); ++k) {
    const MeshWall& m = sim.meshes()[k];
    if (!m.present) continue;
    for (const Eigen::Vector3d& x : sim.scene().patterns[k].mesh.vertices) {
      const Eigen::Vector3d world = x + m.offset_m;
      points->InsertNextPoint(world.data());
    }
  }
  points->Modified();
}
}  // namespace

bool update_walls_polydata(vtkPolyData* pd, const Simulation& sim, const Sample& s) {
  const std::vector<Eigen::Vector2d> outline = footprint_outline(sim.scene().flask, kWallSegments);
  const std::vector<WallCell> cells = wall_cells(sim, outline);
  vtkPoints* points = pd->GetPoints();
  auto* pressure = vtkDoubleArray::SafeDownCast(pd->GetCellData()->GetArray("pressure_Pa"));
  auto* contacts = vtkIntArray::SafeDownCast(pd->GetCellData()->GetArray("contacts"));
  if (!points || !pressure || !contacts || pd->GetNumberOfCells() != static_cast<vtkIdType>(cells.size())) return false;
  const vtkIdType before = points->GetNumberOfPoints();
  wall_points(sim, outline, points);
  if (points->GetNumberOfPoints() != before) return false;  // the cells no longer match (cannot happen with equal cells)
  if (!update_sample_fields(pd->GetFieldData(), s)) return false;
  wall_cell_loads(sim, s, cells, pressure, contacts);
  pd->Modified();
  return true;
}

vtkSmartPointer<vtkPolyData> walls_polydata(const Simulation& sim, const Sample& s) {
  const std::vector<Eigen::Vector2d> outline = footprint_outline(sim.scene().flask, kWallSegments);
  const vtkIdType ring = static_cast<vtkIdType>(outline.size());
  const std::vector<WallCell> cells = wall_cells(sim, outline);
  auto points = vtkSmartPointer<vtkPoints>::New();
  wall_points(sim, outline, points);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  const auto disc = [&](vtkIdType first) {
    polys->InsertNextCell(ring);
    for (vtkIdType k = 0; k < ring; ++k) polys->InsertCellPoint(first + k);
  };
  disc(0);
  for (vtkIdType k = 0; k < ring; ++k) {
    const vtkIdType q[4] = {k, (k + 1) % ring, ring + (k + 1) % ring, ring + k};
    polys->InsertNextCell(4, q);
  }
  vtkIdType first = 2 * ring;
  if (sim.plate().present) {
    disc(first);
    first += ring;
  }
  for (std::size_t k = 0; k < sim.meshes().size(); ++k) {
    if (!sim.meshes()[k].present) continue;
    const SurfaceMesh& mesh = sim.scene().patterns[k].mesh;
    for (const std::array<int, 3>& t : mesh.triangles) {
      const vtkIdType ids[3] = {first + t[0], first + t[1], first + t[2]};
      polys->InsertNextCell(3, ids);
    }
    first += static_cast<vtkIdType>(mesh.vertices.size());
  }
  auto wall = vtkSmartPointer<vtkIntArray>::New();
  wall->SetName("wall");
  auto pattern = vtkSmartPointer<vtkIntArray>::New();
  pattern->SetName("pattern");
  for (const WallCell& c : cells) {
    wall->InsertNextValue(static_cast<int>(c.role));
    pattern->InsertNextValue(c.pattern);
  }
  auto pressure = vtkSmartPointer<vtkDoubleArray>::New();
  pressure->SetName("pressure_Pa");
  auto contacts = vtkSmartPointer<vtkIntArray>::New();
  contacts->SetName("contacts");
  wall_cell_loads(sim, s, cells, pressure, contacts);
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  pd->GetCellData()->AddArray(wall);
  if (!sim.meshes().empty()) pd->GetCellData()->AddArray(pattern);
  pd->GetCellData()->AddArray(pressure);
  pd->GetCellData()->AddArray(contacts);
  add_sample_fields(pd, s);
  return pd;
}

std::string file_target_problem(const std::string& path) {
  const fs::path target(path);
  std::error_code ec;
  if (!target.has_filename() || fs::is_directory(target, ec))
    return path + " is a directory: name a file in it";
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (!fs::is_directory(folder, ec)) return path + ": no folder " + folder.string() + " to write it in";
  return "";
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  const fs::path target(path);
  if (const std::string problem = file_target_problem(path); !problem.empty())
    throw std::runtime_error("cannot write " + problem);
  const fs::path tmp = target.parent_path() / ("." + target.filename().string() + ".tmp");
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  out << contents;
  out.close();  // a full disk often shows only here, when the last buffer is written
  if (!out) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error("cannot write " + target.string() + ": " + std::strerror(errno) +
                             " (the previous version is kept)");
  }
  fs::rename(tmp, target);
}

PvdSeries::PvdSeries(std::string dir, std::string name, std::string compression, Piece piece)
    : dir_(std::move(dir)), name_(std::move(name)), compression_(std::move(compression)), piece_(piece) {
  if (compression_ != "zlib" && compression_ != "lz4" && compression_ != "none")
    throw std::invalid_argument("snapshot compression must be zlib, lz4 or none, not " + compression_);
  fs::create_directories(fs::path(dir_) / name_);
}

namespace {
// Piece `rank`'s file of an entry's snapshot in pieces (named as VTK's parallel writer names it).
std::string piece_name(const std::string& entry, int rank) {
  const fs::path e(entry);
  return (e.parent_path() / (e.stem().string() + "_" + std::to_string(rank) + ".vtp")).string();
}

// The index NAME_NNNNNN.pvtp that a piece file NAME_NNNNNN_RANK.vtp belongs to (piece_name's
// inverse, file names alone), or "" for another file.
std::string index_of_piece(const std::string& file) {
  const std::size_t cut = file.rfind('_'), end = file.size() - 4;
  const bool piece = cut != std::string::npos && file.size() > 4 && file.compare(end, 4, ".vtp") == 0 &&
                     cut + 1 < end && file.find_first_not_of("0123456789", cut + 1) == end;
  return piece ? file.substr(0, cut) + ".pvtp" : "";
}
}  // namespace

PvdSeries::PvdSeries(std::string dir, std::string name, std::string compression, Entries entries, Piece piece,
                     int ranks_before)
    : PvdSeries(std::move(dir), std::move(name), std::move(compression), piece) {
  entries_ = std::move(entries);
  synced_ = entries_.size();
  const bool same_ranks = ranks_before == 0 || ranks_before == piece_.count;
  std::set<std::string> kept;
  for (const auto& [t, file] : entries_) {
    if (same_ranks || piece_.rank == 0) {
      const fs::path own = fs::path(dir_) / (same_ranks ? own_file(file) : file);
      if (!fs::is_regular_file(own))
        throw std::runtime_error("cannot continue " + name_ + ".pvd: the snapshot " + own.string() +
                                 " of the checkpoint is missing");
    }
    kept.insert(fs::path(file).filename().string());
  }
  if (piece_.rank != 0) return;  // the first rank's to clear and list
  // What is kept: the snapshots listed, and the pieces of those in pieces (on whatever rank count
  // wrote them).
  fs::create_directories(fs::path(dir_) / name_);
  for (const auto& e : fs::directory_iterator(fs::path(dir_) / name_)) {
    const std::string file = e.path().filename().string();
    if (!kept.count(file) && !kept.count(index_of_piece(file))) fs::remove(e.path());
  }
  write_collection();
}

std::string PvdSeries::own_file(const std::string& entry) const {
  return piece_.count == 1 ? entry : piece_name(entry, piece_.rank);
}

void PvdSeries::sync_new() {
  for (; synced_ < entries_.size(); ++synced_) sync_file((fs::path(dir_) / own_file(entries_[synced_].second)).string());
}

namespace {
// The writer of one snapshot: a whole file, or on a rank of several its piece (and, on the first
// rank, the index of the pieces: VTK's parallel writer, told which piece of how many this is).
vtkSmartPointer<vtkXMLWriter> snapshot_writer(const Piece& piece) {
  if (piece.count == 1) return vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  auto w = vtkSmartPointer<vtkXMLPPolyDataWriter>::New();
  w->SetNumberOfPieces(piece.count);
  w->SetStartPiece(piece.rank);
  w->SetEndPiece(piece.rank);
  w->SetWriteSummaryFile(piece.rank == 0);
  // Each rank writes alone: with ParaView's MPI controller set up (Catalyst under mpirun) the writer
  // would otherwise meet the other ranks in collectives of its own, which they never call.
  w->SetController(nullptr);
  return w;
}

// VTK's parallel writer, without an MPI controller of its own here, lists the pieces this process
// wrote (the first) in the index: it is given every rank's.
void list_every_piece(const fs::path& index, int count) {
  std::ifstream in(index);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto piece = [&](int r) { return "<Piece Source=\"" + piece_name(index.filename().string(), r) + "\"/>"; };
  const std::string first = piece(0);
  const std::size_t at = s.find(first);
  if (at == std::string::npos) throw std::runtime_error("cannot write " + index.string() + ": it lists no piece 0");
  std::string every = first;
  for (int r = 1; r < count; ++r) every += "\n    " + piece(r);
  s.replace(at, first.size(), every);
  write_file_atomically(index.string(), s);
}
}  // namespace

void PvdSeries::write(vtkPolyData* data, double time_s) {
  std::ostringstream file;
  file << name_ << "/" << name_ << "_" << std::setw(6) << std::setfill('0') << entries_.size()
       << (piece_.count > 1 ? ".pvtp" : ".vtp");
  const fs::path path = fs::path(dir_) / file.str();
  // The file this process writes: the piece's (named as VTK's parallel writer names it) or the whole.
  const fs::path written = fs::path(dir_) / own_file(file.str());
  vtkSmartPointer<vtkXMLWriter> writer = snapshot_writer(piece_);
  writer->SetFileName(path.c_str());
  writer->SetInputData(data);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  if (compression_ == "zlib") writer->SetCompressorTypeToZLib();
  else if (compression_ == "lz4") writer->SetCompressorTypeToLZ4();
  else writer->SetCompressorTypeToNone();
  // Write() returns 1 on a full disk too: the error code tells. A half-written file is removed, so
  // the .pvd (not rewritten) lists only whole ones.
  const KeepingMessages quiet;  // a full disk is said once, by gsdem
  if (writer->Write() != 1 || writer->GetErrorCode() != vtkErrorCode::NoError || !fs::is_regular_file(written)) {
    const std::string why = vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode());
    std::error_code ignored;
    fs::remove(written, ignored);
    throw std::runtime_error("cannot write " + written.string() + ": " + why);
  }
  if (piece_.count > 1 && piece_.rank == 0) list_every_piece(path, piece_.count);
  entries_.emplace_back(time_s, file.str());
  if (piece_.rank != 0) return;
  try {
    write_collection();
  } catch (const std::exception&) {
    // The .pvd keeps its previous version: the snapshot it does not list goes too.
    entries_.pop_back();
    std::error_code ignored;
    fs::remove(written, ignored);
    fs::remove(path, ignored);
    throw;
  }
}

void PvdSeries::write_collection() const {
  std::ostringstream x;
  x << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  x << std::setprecision(12);
  for (const auto& [t, file] : entries_)
    x << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
  x << "  </Collection>\n</VTKFile>\n";
  write_file_atomically((fs::path(dir_) / (name_ + ".pvd")).string(), x.str());
}

}  // namespace gsdem
