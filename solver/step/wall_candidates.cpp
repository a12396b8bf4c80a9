#include "step/wall_candidates.hpp"

#include <algorithm>
#include <cmath>

#include "contact/contact_table.hpp"
#include "step/neighbours.hpp"
#include "step/particles.hpp"

namespace gsdem {

namespace {

bool same_surface(const AnalyticWall& a, const AnalyticWall& b) {
  return a.present == b.present && a.shape == b.shape && a.normal == b.normal;
}

// How far the wall has come into the flask since `then` (the same surface).
double wall_travel_m(const AnalyticWall& now, const AnalyticWall& then) {
  return now.shape == AnalyticWall::Shape::kPlane ? now.offset_m - then.offset_m : then.radius_m - now.radius_m;
}

// How far the bed may have come towards the wall since the list's build: -n.s (a plane) or
// |s_xy| (the cylinder), plus half the skin.
double bed_approach_m(const AnalyticWall& w, const std::array<double, 3>& s, double skin_m) {
  const double common = w.shape == AnalyticWall::Shape::kPlane
                            ? -(w.normal.x() * s[0] + w.normal.y() * s[1] + w.normal.z() * s[2])
                            : std::sqrt(s[0] * s[0] + s[1] * s[1]);
  return common + skin_m / 2;
}

}  // namespace

const std::uint8_t* WallCandidates::update(const WallTable& walls, const Particles& p, const NeighbourList& list,
                                           const ContactTable& table, const std::array<double, 3>* shift_m, int begin,
                                           int end, std::vector<double>& wall_history, int history_doubles) {
  if (!shift_m) {
    near_.assign(end - begin, 0xff);
    build_ = -1;  // taken anew once the shift is known
    return near_.data();
  }
  if (build_ != list.builds() || begin_ != begin || end_ != end) {
    near_.assign(end - begin, 0);
    for (Taken& t : taken_) t.valid = false;
    build_ = list.builds();
    begin_ = begin;
    end_ = end;
  }
  const double skin_m = list.skin_m();
  // Far above the rounding of the gaps and displacements (1e-16 m in a flask of 0.1 m).
  const double slack_m = 1e-6 * skin_m;
  for (int w = 0; w < walls.size(); ++w) {
    const AnalyticWall& wall = walls.walls[w];
    Taken& t = taken_[w];
    const double bed_m = bed_approach_m(wall, *shift_m, skin_m);
    if (t.valid && same_surface(wall, t.wall) && bed_m + wall_travel_m(wall, t.wall) + slack_m <= t.margin_m) continue;
    take(w, wall, bed_m + skin_m / 2, p, list, table, wall_history, history_doubles, walls.size());
  }
  return near_.data();
}

void WallCandidates::take(int w, const AnalyticWall& wall, double margin_m, const Particles& p,
                          const NeighbourList& list, const ContactTable& table, std::vector<double>& wall_history,
                          int history_doubles, int wall_count) {
  taken_[w] = {true, wall, margin_m};
  const std::uint8_t bit = 1u << w;
  for (int i = begin_; i < end_; ++i) {
    std::uint8_t& near = near_[i - begin_];
    // Not there: no contact, and its springs are kept as they are (the force loop skips it too).
    if (!wall.present) {
      near &= ~bit;
      continue;
    }
    // The force loop's own geometry (walls.hpp), at the build's position.
    const Eigen::Map<const Eigen::Vector3d> built_at(list.built_at(i));
    const double gap_m = -wall_contact(wall, built_at, p.radius[i]).delta - table.wall[p.cls[i]].range_m;
    if (!(gap_m >= margin_m)) {  // a NaN is tested too, where the guards see it
      near |= bit;
      continue;
    }
    near &= ~bit;
    if (history_doubles == 0) continue;
    double* spring = &wall_history[(static_cast<std::size_t>(i) * wall_count + w) * history_doubles];
    if (std::any_of(spring, spring + history_doubles, [](double h) { return h != 0 || std::signbit(h); }))
      std::fill(spring, spring + history_doubles, 0.0);
  }
}

}  // namespace gsdem
