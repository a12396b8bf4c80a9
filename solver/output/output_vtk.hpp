// VTK output of the contract (docs/output.md): particles.pvd + particles/particles_NNNNNN.vtp and
// walls.pvd + walls/walls_NNNNNN.vtp, through VTK's XML writers (binary appended, zlib by default).
// Each .pvd is rewritten through a temporary file and renamed after every snapshot, so an
// interrupted run leaves a valid collection of the files written so far.
#pragma once
#include <string>
#include <vector>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "output/piece.hpp"

namespace gsdem {

class Simulation;
struct Sample;

// The particles as vtkPolyData, one vertex per element (on a rank of several, per own element:
// its piece of the snapshot), with the contract's point data. Arrays that
// the solver stores in VTK's layout (positions, velocities, radii, ids...) are wrapped without a
// copy, so the result is valid only while the simulation is unchanged (write or copy it at once).
vtkSmartPointer<vtkPolyData> particles_polydata(const Simulation& sim, const Sample& s);
// Brings particles data made by particles_polydata up to date in place: the arrays are pointed at
// the solver's storage again (a neighbour-list rebuild re-orders it), coordination and the field
// values are refreshed, no VTK object is made. False when it cannot (the element count changed).
bool update_particles_polydata(vtkPolyData* pd, const Simulation& sim, const Sample& s);
// The flask's side (a cylinder or a box's four sides), bottom and (when present) the plate as
// polygons; cell data `wall` (0 bottom, 1 side, 2 plate); field data plate_z_m and the pressures.
vtkSmartPointer<vtkPolyData> walls_polydata(const Simulation& sim, const Sample& s);
// Brings walls data made by walls_polydata up to date in place (the plate's height, the sample's
// field values), creating no VTK object: in situ, every vtkX::New() walks ParaView's object
// factories. Returns false when it cannot (the plate came or went since): then make it anew.
bool update_walls_polydata(vtkPolyData* pd, const Simulation& sim, const Sample& s);

class PvdSeries {
 public:
  using Entries = std::vector<std::pair<double, std::string>>;  // (time_s, file relative to DIR)
  // Writes DIR/NAME.pvd and DIR/NAME/NAME_NNNNNN.vtp, compressed with zlib, lz4 or none
  // (output.compression). A run on several ranks writes each snapshot in pieces, in the format of
  // VTK's parallel XML writers: each rank its DIR/NAME/NAME_NNNNNN_RANK.vtp, the first rank the
  // index DIR/NAME/NAME_NNNNNN.pvtp that the .pvd (the first rank's too) lists.
  PvdSeries(std::string dir, std::string name, std::string compression = "zlib", Piece piece = {});
  // Continues the series of a restored run with the snapshots it had at the checkpoint: the .pvd
  // lists those again, later snapshots are removed (by the first rank, on several). Refuses when
  // one of those (this process's piece of it, on several) is missing. A run continued on another
  // rank count than `ranks_before`, which wrote the snapshots so far, keeps their pieces as they
  // are (the first rank checks their files).
  PvdSeries(std::string dir, std::string name, std::string compression, Entries entries, Piece piece = {},
            int ranks_before = 0);
  void write(vtkPolyData* data, double time_s);
  int count() const { return static_cast<int>(entries_.size()); }
  double last_time_s() const { return entries_.empty() ? -1.0 : entries_.back().first; }
  const Entries& entries() const { return entries_; }
  // Syncs the snapshots (this process's pieces) written since the last call to disk (before a
  // checkpoint refers to them).
  void sync_new();
  // The file this process writes of an entry's snapshot (relative to DIR): the entry's own, or on
  // a rank of several its piece.
  std::string own_file(const std::string& entry) const;

 private:
  void write_collection() const;
  std::string dir_, name_, compression_;
  Piece piece_;
  Entries entries_;
  std::size_t synced_ = 0;
};

// Writes a whole file through DIR/.NAME.tmp and a rename, so readers never see half of it.
// Refuses a path file_target_problem finds fault with, before it writes anything.
void write_file_atomically(const std::string& path, const std::string& contents);

// Why `path` cannot take a file written by write_file_atomically (a directory, a name ending in
// '/', a folder that does not exist), or empty: for a command to refuse before hours of work.
std::string file_target_problem(const std::string& path);

}  // namespace gsdem
