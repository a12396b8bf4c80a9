#include "step/mesh_wall.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace gsdem {

namespace {
constexpr double kOnFeature = 1e-9;  // relative: a barycentric weight below it is zero
// Relative, on a triangle's plane distance: no point of it is nearer than its plane, and a margin
// far beyond the round-off of the nearest point's distance keeps every contact the plane test passes.
constexpr double kPlaneMargin = 1e-9;

ClosestPoint on_edge(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double t, int edge, int first_vertex,
                     int second_vertex) {
  if (t < kOnFeature) return {from, MeshFeature::kVertex, first_vertex};
  if (t > 1 - kOnFeature) return {to, MeshFeature::kVertex, second_vertex};
  return {from + t * (to - from), MeshFeature::kEdge, edge};
}
}  // namespace

ClosestPoint closest_point_on_triangle(const MeshTriangle& t, const Eigen::Vector3d& p) {
  const Eigen::Vector3d &a = t.a, &b = t.b, &c = t.c;
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return {a, MeshFeature::kVertex, 0};
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return {b, MeshFeature::kVertex, 1};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return on_edge(a, b, d1 / (d1 - d3), 0, 0, 1);
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return {c, MeshFeature::kVertex, 2};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return on_edge(c, a, 1 - d2 / (d2 - d6), 2, 2, 0);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return on_edge(b, c, (d4 - d3) / ((d4 - d3) + (d5 - d6)), 1, 1, 2);
  const double denom = 1 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom, u = 1 - v - w;
  // Inside the face; on an edge or a vertex when a weight is (nearly) zero.
  const int zeros = (u < kOnFeature) + (v < kOnFeature) + (w < kOnFeature);
  const Eigen::Vector3d q = a + v * ab + w * ac;
  if (zeros == 0) return {q, MeshFeature::kFace, 0};
  if (zeros >= 2) {
    const int vertex = u >= v && u >= w ? 0 : v >= w ? 1 : 2;
    return {vertex == 0 ? a : vertex == 1 ? b : c, MeshFeature::kVertex, vertex};
  }
  return {q, MeshFeature::kEdge, w < kOnFeature ? 0 : u < kOnFeature ? 1 : 2};  // opposite the zero weight
}

MeshWall::MeshWall(const SurfaceMesh& mesh, double reach_m) : MeshWall(mesh, reach_m, kWholePlane) {}

MeshWall::MeshWall(const SurfaceMesh& mesh, double reach_m, const Eigen::AlignedBox2d& within_xy) {
  std::map<std::array<int, 2>, int> edge_of;
  for (std::size_t k = 0; k < mesh.triangles.size(); ++k) {
    if (!triangle_over(mesh, static_cast<int>(k), within_xy)) continue;
    const std::array<int, 3>& v = mesh.triangles[k];
    MeshTriangle t;
    t.a = mesh.vertices[v[0]];
    t.b = mesh.vertices[v[1]];
    t.c = mesh.vertices[v[2]];
    const Eigen::Vector3d n = (t.b - t.a).cross(t.c - t.a);
    t.area_m2 = 0.5 * n.norm();
    t.normal = n / n.norm();
    t.centre = (t.a + t.b + t.c) / 3;
    t.bounding_radius_m = std::sqrt(std::max({(t.a - t.centre).squaredNorm(), (t.b - t.centre).squaredNorm(),
                                              (t.c - t.centre).squaredNorm()}));
    t.vertex = v;
    t.id = static_cast<int>(k);
    for (int j = 0; j < 3; ++j) {
      const std::array<int, 2> e{std::min(v[j], v[(j + 1) % 3]), std::max(v[j], v[(j + 1) % 3])};
      const auto [it, added] = edge_of.emplace(e, static_cast<int>(edges_.size()));
      if (added) edges_.push_back(e);
      t.edge[j] = it->second;
    }
    triangles_.push_back(t);
  }
  // The grid: cells of the reach, over the triangles' box grown by it; each triangle listed in
  // every cell its own box grown by the reach overlaps.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const MeshTriangle& t : triangles_) {
    lo = lo.cwiseMin(t.a).cwiseMin(t.b).cwiseMin(t.c);
    hi = hi.cwiseMax(t.a).cwiseMax(t.b).cwiseMax(t.c);
  }
  if (triangles_.empty()) lo = hi = Eigen::Vector3d::Zero();  // a share without any: one empty cell
  cell_m_ = reach_m;
  origin_ = lo - Eigen::Vector3d::Constant(reach_m);
  for (int d = 0; d < 3; ++d) dims_[d] = std::max(1, static_cast<int>(std::ceil((hi[d] - lo[d] + 2 * reach_m) / cell_m_)));
  const auto cell_range = [&](double from, double to, int d) {
    return std::array<int, 2>{std::clamp(static_cast<int>(std::floor((from - origin_[d]) / cell_m_)), 0, dims_[d] - 1),
                              std::clamp(static_cast<int>(std::floor((to - origin_[d]) / cell_m_)), 0, dims_[d] - 1)};
  };
  const std::size_t cells = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
  std::vector<std::vector<int>> listed(cells);
  for (std::size_t k = 0; k < triangles_.size(); ++k) {
    const MeshTriangle& t = triangles_[k];
    const Eigen::Vector3d tlo = t.a.cwiseMin(t.b).cwiseMin(t.c), thi = t.a.cwiseMax(t.b).cwiseMax(t.c);
    std::array<std::array<int, 2>, 3> r;
    for (int d = 0; d < 3; ++d) r[d] = cell_range(tlo[d] - reach_m, thi[d] + reach_m, d);
    for (int z = r[2][0]; z <= r[2][1]; ++z)
      for (int y = r[1][0]; y <= r[1][1]; ++y)
        for (int x = r[0][0]; x <= r[0][1]; ++x)
          listed[(static_cast<std::size_t>(z) * dims_[1] + y) * dims_[0] + x].push_back(static_cast<int>(k));
  }
  cell_start_.assign(cells + 1, 0);
  for (std::size_t k = 0; k < cells; ++k) cell_start_[k + 1] = cell_start_[k] + static_cast<int>(listed[k].size());
  for (const auto& l : listed) cell_triangles_.insert(cell_triangles_.end(), l.begin(), l.end());
}

int MeshWall::cell_of(const Eigen::Vector3d& p) const {
  std::array<int, 3> cell;
  for (int d = 0; d < 3; ++d) {
    const double c = std::floor((p[d] - origin_[d]) / cell_m_);
    if (!(c >= 0 && c < dims_[d])) return -1;  // off the grid: no triangle within its reach
    cell[d] = static_cast<int>(c);
  }
  return static_cast<int>((static_cast<std::size_t>(cell[2]) * dims_[1] + cell[1]) * dims_[0] + cell[0]);
}

int MeshWall::contacts(const Eigen::Vector3d& x, double reach_m, MeshContact* out, int max_out) const {
  const int k = cell_of(x - offset_m);
  if (k < 0) return 0;
  return contacts(x, reach_m, cell_triangles_.data() + cell_start_[k], cell_start_[k + 1] - cell_start_[k], out,
                  max_out);
}

void MeshWall::candidates(const Eigen::Vector3d& x, double reach_m, double margin_m, std::vector<int>& out) const {
  const Eigen::Vector3d p = x - offset_m;
  const int k = cell_of(p);
  if (k < 0) return;
  for (int e = cell_start_[k]; e < cell_start_[k + 1]; ++e) {
    const MeshTriangle& t = triangles_[cell_triangles_[e]];
    const double beyond = reach_m + margin_m + t.bounding_radius_m;
    // Within reach of its bounding sphere and of its plane.
    if ((p - t.centre).squaredNorm() < beyond * beyond &&
        std::abs(t.normal.dot(p - t.a)) < (reach_m + margin_m) * (1 + kPlaneMargin))
      out.push_back(cell_triangles_[e]);
  }
}

int MeshWall::contacts(const Eigen::Vector3d& x, double reach_m, const int* candidates, int count, MeshContact* out,
                       int max_out) const {
  if (count == 0) return 0;  // most elements, away from the pattern: not even the buffers below
  const Eigen::Vector3d p = x - offset_m;
  // The candidates: every one's nearest feature within reach (some 30 with 2.5 mm triangles and
  // 5 mm elements; all of them, however fine the mesh: the rules below need every triangle around
  // an edge). Per thread, reused: no allocation once grown.
  thread_local std::vector<MeshContact> found, keep;
  found.clear();
  keep.clear();
  for (int e = 0; e < count; ++e) {
    const int ti = candidates[e];
    const MeshTriangle& t = triangles_[ti];
    // Most triangles a cell lists are out of this centre's reach: a sphere test first.
    const double beyond = reach_m + t.bounding_radius_m;
    if ((p - t.centre).squaredNorm() >= beyond * beyond) continue;
    // Then the plane's (kPlaneMargin).
    const double h = t.normal.dot(p - t.a);
    if (std::abs(h) >= reach_m * (1 + kPlaneMargin)) continue;
    const ClosestPoint q = closest_point_on_triangle(t, p);
    if (q.feature == MeshFeature::kFace) {
      // The face's own normal: the distance and direction without the round-off of the point.
      if (!(std::abs(h) < reach_m)) continue;
      found.push_back({ti, MeshFeature::kFace, ti, h >= 0 ? t.normal : Eigen::Vector3d(-t.normal), std::abs(h)});
    } else {
      const Eigen::Vector3d d = p - q.point;
      const double dist2 = d.squaredNorm();
      if (!(dist2 < reach_m * reach_m) || dist2 == 0) continue;
      const double dist = std::sqrt(dist2);
      found.push_back({ti, q.feature, q.feature == MeshFeature::kEdge ? t.edge[q.index] : t.vertex[q.index], d / dist, dist});
    }
  }
  const int n = static_cast<int>(found.size());
  // Each contact once (the header's rules): an edge or a vertex is the sphere's contact only when
  // every triangle around it found it too (their nearest point is on it, not nearer elsewhere).
  const auto elsewhere_on_triangle_with = [&](const MeshContact& c, auto&& has_feature) {
    for (int j = 0; j < n; ++j) {
      const MeshContact& d = found[j];
      if ((d.feature != c.feature || d.feature_id != c.feature_id) && has_feature(triangles_[d.triangle])) return true;
    }
    return false;
  };
  for (int j = 0; j < n; ++j) {
    const MeshContact& c = found[j];
    if (c.feature == MeshFeature::kEdge &&
        elsewhere_on_triangle_with(c, [&](const MeshTriangle& t) {
          return t.edge[0] == c.feature_id || t.edge[1] == c.feature_id || t.edge[2] == c.feature_id;
        }))
      continue;
    if (c.feature == MeshFeature::kVertex &&
        elsewhere_on_triangle_with(c, [&](const MeshTriangle& t) {
          return t.vertex[0] == c.feature_id || t.vertex[1] == c.feature_id || t.vertex[2] == c.feature_id;
        }))
      continue;
    // The same edge or vertex found by another triangle: keep the nearer.
    bool merged = false;
    if (c.feature != MeshFeature::kFace)
      for (MeshContact& m : keep)
        if (m.feature == c.feature && m.feature_id == c.feature_id) {
          if (c.distance_m < m.distance_m) m = c;
          merged = true;
          break;
        }
    if (!merged) keep.push_back(c);
  }
  int kept = static_cast<int>(keep.size());
  if (kept > max_out) {
    std::partial_sort(keep.begin(), keep.begin() + max_out, keep.end(),
                      [](const MeshContact& l, const MeshContact& r) { return l.distance_m < r.distance_m; });
    kept = max_out;
  }
  std::copy(keep.begin(), keep.begin() + kept, out);
  return kept;
}

double pattern_grid_reach_m(const Scene& scene, const ContactTable& table) {
  double radius_m = 0, range_m = 0;
  for (const ElementClass& c : scene.classes) radius_m = std::max(radius_m, c.diameter_m / 2);
  for (const PairParams& w : table.wall) range_m = std::max(range_m, w.range_m);
  return radius_m + range_m + scene.skin_m;
}

bool triangle_over(const SurfaceMesh& mesh, int t, const Eigen::AlignedBox2d& within_xy) {
  const std::array<int, 3>& v = mesh.triangles[t];
  Eigen::AlignedBox2d box(mesh.vertices[v[0]].head<2>());
  box.extend(mesh.vertices[v[1]].head<2>()).extend(mesh.vertices[v[2]].head<2>());
  return box.intersects(within_xy);
}

Eigen::AlignedBox2d pattern_share_xy_m(const Eigen::AlignedBox2d& column_xy_m, const Eigen::Vector2d& offset_xy_m,
                                       double skin_m, double grid_reach_m) {
  const Eigen::Vector2d grow = Eigen::Vector2d::Constant(2 * skin_m + grid_reach_m);
  return {column_xy_m.min() - grow - offset_xy_m, column_xy_m.max() + grow - offset_xy_m};
}

void match_mesh_slots(double* slots, const MeshContact* contacts, int n, int* slot_of) {
  bool taken[kMeshSlots] = {};
  const auto normal_of = [&](int s) { return Eigen::Map<Eigen::Vector3d>(slots + kMeshSlotDoubles * s); };
  constexpr double kSameContact = 0.7071067811865476;  // cos 45 degrees
  for (int c = 0; c < n; ++c) {
    slot_of[c] = -1;
    double best = kSameContact;
    for (int s = 0; s < kMeshSlots; ++s) {
      const double dot = normal_of(s).dot(contacts[c].normal);  // 0 for a free slot (its normal is zero)
      if (!taken[s] && dot > best) {
        best = dot;
        slot_of[c] = s;
      }
    }
    if (slot_of[c] >= 0) taken[slot_of[c]] = true;
  }
  // New contacts take the slots no contact continues in; those are cleared first (a free slot is
  // all zeros already: most elements, touching no pattern, write nothing).
  for (int s = 0; s < kMeshSlots; ++s)
    if (!taken[s] && mesh_slot_in_use(slots, s))
      std::fill(slots + kMeshSlotDoubles * s, slots + kMeshSlotDoubles * (s + 1), 0.0);
  for (int c = 0; c < n; ++c) {
    if (slot_of[c] >= 0) continue;
    for (int s = 0; s < kMeshSlots; ++s)
      if (!taken[s]) {
        taken[s] = true;
        slot_of[c] = s;
        break;
      }
  }
  for (int c = 0; c < n; ++c)
    if (slot_of[c] >= 0) normal_of(slot_of[c]) = contacts[c].normal;
}

}  // namespace gsdem
