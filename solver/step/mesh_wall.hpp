// A wall made of triangles: a pattern read from STL, fixed on the bottom plate, carried by the
// squeeze plate or moving on its own. An element against it meets the nearest feature of each
// triangle near it (the face, an edge or a vertex) and is pushed along the line from that point to
// its centre, by the same contact law as the flat walls.
//
// Triangles share edges and vertices, so a sphere over a shared edge finds it twice, and over a
// face near an edge it finds the face and the edge. Each contact is counted once: a face is always
// a contact; an edge or a vertex only when every triangle around it that is in reach found its
// nearest point there (a triangle whose nearest point is elsewhere, on its face or another edge,
// is nearer: the sphere is not in the edge's or vertex's region), and then once however many
// triangles found it.
// On a flat triangulated plane that leaves exactly the one contact of the analytic plane, at a
// face, an edge or a vertex; in a concave corner each face is its own contact, as each wall of an
// analytic box is.
//
// The triangles are found through a cell grid over the mesh: an element looks at the one cell its
// centre is in, which lists every triangle within reach of a centre anywhere in it. The cost grows
// with the triangles near elements, not with the mesh. In the force loop an element does not look
// the grid up at every step: its candidates (MeshCandidates) are listed with its neighbour list,
// within the list's skin, and met in the grid's order, so the contacts are the same.
//
// On a rank of a run on several, a MeshWall holds only the triangles the rank's elements can meet
// (those over its column grown by their reach, in x and y: pattern_share_xy_m): a foundry's fine
// pattern is not held whole by every rank. Its triangles keep their order, so the contacts are met in the same order as with
// the whole mesh, and each knows its number in the whole mesh, which the loads are kept by.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "contact/contact_table.hpp"
#include "scene/scene.hpp"
#include "scene/surface_mesh.hpp"

namespace gsdem {

enum class MeshFeature { kFace, kEdge, kVertex };

struct MeshTriangle {
  Eigen::Vector3d a, b, c;        // in the mesh's frame (m)
  Eigen::Vector3d normal;         // unit, (b - a) x (c - a): outward for an outward-facing mesh
  std::array<int, 3> vertex;      // ids of a, b, c
  std::array<int, 3> edge;        // ids of ab, bc, ca
  double area_m2;
  Eigen::Vector3d centre;         // of the sphere around it (m): the centroid
  double bounding_radius_m;       // every point of it within this of the centre
  int id;                         // its index among the whole mesh's (SurfaceMesh::triangles)
};

// One contact of a sphere with the mesh, after the features found twice were merged.
struct MeshContact {
  int triangle;             // the triangle it is counted on (in triangles(); its loads go to its id)
  MeshFeature feature;
  int feature_id;           // the triangle's index, the edge's or the vertex's
  Eigen::Vector3d normal;   // unit, from the surface point to the centre
  double distance_m;        // from the surface point to the centre
};

// The closest point of a triangle to p and the feature it is on (Ericson, Real-Time Collision
// Detection, 2005, 5.1.5). A point within a relative 1e-9 of an edge or a vertex counts as on it,
// so that two triangles that meet there agree on the feature whatever their round-off.
struct ClosestPoint {
  Eigen::Vector3d point;
  MeshFeature feature;
  int index;  // the edge (0 ab, 1 bc, 2 ca) or the vertex (0 a, 1 b, 2 c) of the triangle
};
ClosestPoint closest_point_on_triangle(const MeshTriangle& t, const Eigen::Vector3d& p);

class MeshWall {
 public:
  MeshWall() = default;
  // `reach_m`: the largest distance from a centre at which a contact can act (the largest element
  // radius plus the walls' largest force range); the grid lists the triangles within it.
  MeshWall(const SurfaceMesh& mesh, double reach_m);
  // Only the triangles whose box meets `within_xy` in x and y (in the mesh's frame; a rank's share).
  MeshWall(const SurfaceMesh& mesh, double reach_m, const Eigen::AlignedBox2d& within_xy);
  // The whole plane: within it, the whole mesh.
  static inline const Eigen::AlignedBox2d kWholePlane{Eigen::Vector2d::Constant(-INFINITY),
                                                      Eigen::Vector2d::Constant(INFINITY)};

  // The contacts of a sphere centred at x (world frame) with surface points closer than reach_m
  // (at most the grid's reach); at most `max_out` of them, the nearest. Returns the count.
  int contacts(const Eigen::Vector3d& x, double reach_m, MeshContact* out, int max_out) const;
  // The same among `count` candidate triangles (in ascending order, as candidates() lists them),
  // which must hold every triangle within reach_m of x.
  int contacts(const Eigen::Vector3d& x, double reach_m, const int* candidates, int count, MeshContact* out,
               int max_out) const;
  // Appends to `out` the triangles a sphere centred within margin_m of x may meet within reach_m
  // (reach_m + margin_m at most the grid's reach): those whose bounding sphere and whose plane are
  // within reach_m + margin_m of x, in ascending order.
  void candidates(const Eigen::Vector3d& x, double reach_m, double margin_m, std::vector<int>& out) const;

  const std::vector<MeshTriangle>& triangles() const { return triangles_; }
  // Where the mesh is: its frame is the world's shifted by this (m); and its velocity (m/s).
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
  bool present = true;
  int first_triangle = 0;  // its first triangle's number among all the run's mesh triangles

 private:
  std::vector<MeshTriangle> triangles_;
  std::vector<std::array<int, 2>> edges_;  // vertex ids
  // The cell grid, in the mesh's frame: cells of cell_m from origin_, dims_ of them; cell k lists
  // cell_triangles_[cell_start_[k] .. cell_start_[k + 1]).
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double cell_m_ = 1;
  std::array<int, 3> dims_{0, 0, 0};
  std::vector<int> cell_start_, cell_triangles_;
  int cell_of(const Eigen::Vector3d& p) const;  // p in the mesh's frame; -1 off the grid
};

// The reach of a scene's patterns' grids: the largest element's radius, the walls' largest force
// range and the neighbour list's skin (MeshCandidates).
double pattern_grid_reach_m(const Scene& scene, const ContactTable& table);
// Whether triangle t's box meets within_xy in x and y: a MeshWall over within_xy holds it.
bool triangle_over(const SurfaceMesh& mesh, int t, const Eigen::AlignedBox2d& within_xy);
// What a rank of several holds of a pattern at offset_xy_m (the cross-section, in its frame;
// Simulation::cut_meshes): the triangles over its column grown by twice the skin and the grid's
// reach. Its elements' candidates are listed around where they were at a list build, in the
// column or half the skin beyond it (after a build that did not migrate them: a restart); they go
// half the skin further, and the pattern a margin of the skin before it is cut again.
Eigen::AlignedBox2d pattern_share_xy_m(const Eigen::AlignedBox2d& column_xy_m, const Eigen::Vector2d& offset_xy_m,
                                       double skin_m, double grid_reach_m);

// For each element, the triangles of one mesh it may meet until its neighbour list is built again
// (MeshWall::candidates around the element's centre of that build, a margin of the list's skin):
// an element moves less than half the skin before its list is rebuilt, and the candidates are
// listed again (Simulation::list_mesh_candidates) with each list, or once the mesh has moved a
// quarter of the skin.
struct MeshCandidates {
  std::vector<int> start, triangles;  // element i's: triangles[start[i] .. start[i + 1])
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();  // the mesh's offset when they were listed
  const int* of(int i) const { return triangles.data() + start[i]; }
  int count(int i) const { return start[i + 1] - start[i]; }
};

// The tangential springs of an element's mesh contacts, kept from step to step. A contact that
// slides from one triangle onto the next keeps its spring: the springs are kept by the contact's
// normal, not by triangle (on a flat plane the normal does not change at the shared edge).
constexpr int kMeshSlots = 4;            // contacts with springs per element; more: no spring kept
constexpr int kMeshSlotDoubles = 6;      // the normal it had (3) and its spring (3)
// For each of `n` contacts, the slot whose last normal is nearest its normal (within 45 degrees),
// else a free slot; -1 when none is left. Slots no contact took are cleared (the contact ended).
void match_mesh_slots(double* slots, const MeshContact* contacts, int n, int* slot_of);
// Whether slot s holds a contact: a free slot's normal is zero.
inline bool mesh_slot_in_use(const double* slots, int s) {
  const double* n = slots + kMeshSlotDoubles * s;
  return n[0] != 0 || n[1] != 0 || n[2] != 0;
}

}  // namespace gsdem
