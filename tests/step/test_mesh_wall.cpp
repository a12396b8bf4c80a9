// Mesh walls: a sphere meets the nearest feature of each triangle (face, edge, vertex) and each
// contact counts once. The checks are against the analytic walls, which the mesh must reproduce
// where it is the same surface: a triangulated plane is the bottom, a triangulated corner is the box's.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "step/mesh_wall.hpp"
#include "step/simulation.hpp"
#include "support.hpp"

using namespace gsdem;
using V = Eigen::Vector3d;

namespace {

// A square of side `size` at height z, cut into n x n cells of two triangles each, the diagonals
// alternating (so a vertex is shared by 4 or 8 triangles), facing +z.
SurfaceMesh plane_grid(int n, double size, double z, const V& origin = V::Zero()) {
  SurfaceMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.vertices.push_back(origin + V(size * i / n, size * j / n, z));
  const auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2 == 0) {
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
      } else {
        m.triangles.push_back({a, b, d});
        m.triangles.push_back({b, c, d});
      }
    }
  return m;
}

// Appends the triangles of `part` to `m` (vertices not shared).
void append(SurfaceMesh& m, const SurfaceMesh& part) {
  const int first = static_cast<int>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), part.vertices.begin(), part.vertices.end());
  for (auto t : part.triangles) m.triangles.push_back({t[0] + first, t[1] + first, t[2] + first});
}

// The box around a mesh's vertices.
Eigen::AlignedBox3d box_of(const SurfaceMesh& m) {
  Eigen::AlignedBox3d box;
  for (const V& x : m.vertices) box.extend(x);
  return box;
}

Pattern pattern_of(const SurfaceMesh& m) {
  Pattern p;
  p.name = "test";
  p.mesh = m;
  return p;
}

// The force and torque on one element, at t = 0 and after `steps` steps.
struct Load {
  V force, torque;
};
Load load_on(const Simulation& sim) {
  return {V(sim.particles().force.data()), V(sim.particles().torque.data())};
}

void check_equal(const Load& mesh, const Load& analytic, double rel) {
  REQUIRE(analytic.force.norm() > 0);
  CHECK((mesh.force - analytic.force).norm() <= rel * analytic.force.norm());
  CHECK((mesh.torque - analytic.torque).norm() <= rel * std::max(analytic.torque.norm(), 1e-300) + 1e-300);
}

const char* kContactEffects = "hcss, damping, friction, rolling";

}  // namespace

TEST_CASE("the closest point of a triangle is on its face, an edge or a vertex", "[mesh_wall]") {
  MeshTriangle t;
  t.a = V(0, 0, 0);
  t.b = V(1, 0, 0);
  t.c = V(0, 1, 0);
  ClosestPoint q = closest_point_on_triangle(t, V(0.2, 0.3, 0.5));
  CHECK(q.feature == MeshFeature::kFace);
  CHECK((q.point - V(0.2, 0.3, 0)).norm() < 1e-15);
  q = closest_point_on_triangle(t, V(0.5, -0.2, 0.1));  // beyond ab
  CHECK(q.feature == MeshFeature::kEdge);
  CHECK(q.index == 0);
  CHECK((q.point - V(0.5, 0, 0)).norm() < 1e-15);
  q = closest_point_on_triangle(t, V(0.7, 0.7, -0.3));  // beyond bc
  CHECK(q.feature == MeshFeature::kEdge);
  CHECK(q.index == 1);
  CHECK((q.point - V(0.5, 0.5, 0)).norm() < 1e-15);
  q = closest_point_on_triangle(t, V(-0.1, 0.5, 0));  // beyond ca
  CHECK(q.feature == MeshFeature::kEdge);
  CHECK(q.index == 2);
  q = closest_point_on_triangle(t, V(-1, -1, 1));
  CHECK(q.feature == MeshFeature::kVertex);
  CHECK(q.index == 0);
  q = closest_point_on_triangle(t, V(2, -0.1, 0));
  CHECK(q.feature == MeshFeature::kVertex);
  CHECK(q.index == 1);
  q = closest_point_on_triangle(t, V(0.1, 3, 0));
  CHECK(q.feature == MeshFeature::kVertex);
  CHECK(q.index == 2);
  // Over the edge itself (the projection on it, within round-off): the edge, not the face.
  q = closest_point_on_triangle(t, V(0.5, 1e-17, 0.2));
  CHECK(q.feature == MeshFeature::kEdge);
}

TEST_CASE("a sphere over a triangulated plane has one contact, at a face, an edge or a vertex", "[mesh_wall]") {
  const MeshWall wall(plane_grid(4, 0.04, 0.0), 3e-3);
  const double h = 1.5e-3;
  struct Where {
    V xy;
    MeshFeature feature;
  };
  // Cells are 10 mm: a face, an axis edge, a diagonal, a vertex of 4 and of 8 triangles.
  for (const Where& w : {Where{V(0.013, 0.016, 0), MeshFeature::kFace}, Where{V(0.015, 0.02, 0), MeshFeature::kEdge},
                         Where{V(0.0125, 0.0125, 0), MeshFeature::kEdge}, Where{V(0.01, 0.02, 0), MeshFeature::kVertex},
                         Where{V(0.02, 0.02, 0), MeshFeature::kVertex}}) {
    MeshContact c[8];
    const int n = wall.contacts(w.xy + V(0, 0, h), 3e-3, c, 8);
    INFO("at " << w.xy.transpose());
    REQUIRE(n == 1);
    CHECK(c[0].feature == w.feature);
    CHECK(c[0].distance_m == Approx(h).epsilon(1e-12));
    CHECK((c[0].normal - V::UnitZ()).norm() < 1e-12);
  }
  // A fine mesh: 0.5 mm cells, some 200 triangles within reach of the centre; still one contact.
  const MeshWall fine(plane_grid(80, 0.04, 0.0), 3e-3);
  for (const V& xy : {V(0.0131, 0.0162, 0), V(0.0125, 0.0125, 0), V(0.02, 0.02, 0)}) {
    MeshContact c[8];
    INFO("fine mesh, at " << xy.transpose());
    REQUIRE(fine.contacts(xy + V(0, 0, h), 3e-3, c, 8) == 1);
    CHECK(c[0].distance_m == Approx(h).epsilon(1e-12));
  }
  MeshContact c[8];
  CHECK(wall.contacts(V(0.02, 0.02, 3.1e-3), 3e-3, c, 8) == 0);   // beyond reach
  CHECK(wall.contacts(V(0.2, 0.02, 1e-3), 3e-3, c, 8) == 0);      // off the grid
}

TEST_CASE("a sphere on a triangulated plane feels the analytic bottom's force at faces, edges and vertices", "[mesh_wall]") {
  Scene plain = test::scene_from(test::base_scene(kContactEffects, "flask: {radius_m: 0.05}\n"));
  Scene meshed = plain;
  const double z0 = 0.03;  // the plane, well above the bottom
  meshed.patterns.push_back(pattern_of(plane_grid(4, 0.04, z0, V(-0.02, -0.02, 0))));
  const double R = plain.classes[2].diameter_m / 2, overlap = 4e-5;
  const V v(0.05, -0.03, -0.02), w(3, -5, 2);
  for (const V xy : {V(0.003, -0.004, 0), V(-0.005, 0, 0), V(0.005, 0.005, 0), V(0, 0.01, 0), V(0, 0, 0)}) {
    INFO("at " << xy.transpose());
    Particles a, b;
    test::place(a, plain, 2, xy + V(0, 0, R - overlap), v);
    test::place(b, meshed, 2, xy + V(0, 0, z0 + R - overlap), v);
    a.w(0) = b.w(0) = w;
    Simulation on_bottom(plain, a), on_mesh(meshed, b);
    check_equal(load_on(on_mesh), load_on(on_bottom), 1e-12);
    for (int k = 0; k < 5; ++k) {  // the tangential spring builds up the same (still in contact)
      on_bottom.step();
      on_mesh.step();
    }
    check_equal(load_on(on_mesh), load_on(on_bottom), 1e-12);
  }
}

TEST_CASE("a sphere rolling across the shared edges of a triangulated plane feels no jump", "[mesh_wall][hard]") {
  // The same roll on the analytic bottom and on a plane of 1 mm triangles: the element slides (its
  // spring at the Coulomb limit) and then rolls across axis edges, diagonals and vertices; a spring
  // that restarted at an edge would show there.
  const std::string extra = "flask: {radius_m: 0.05}\n";
  Scene plain = test::scene_from(test::base_scene("hcss, damping, friction, gravity", extra));
  Scene meshed = plain;
  const double z0 = 0.03;
  meshed.patterns.push_back(pattern_of(plane_grid(40, 0.04, z0, V(-0.02, -0.02, 0))));
  const double R = plain.classes[1].diameter_m / 2;
  Particles a, b;
  test::place(a, plain, 1, V(-0.01, -0.004, R - 1e-5));
  test::place(b, meshed, 1, V(-0.01, -0.004, z0 + R - 1e-5));
  Simulation on_bottom(plain, a), on_mesh(meshed, b);
  for (int k = 0; k < 20000; ++k) {  // settle
    on_bottom.step();
    on_mesh.step();
  }
  on_bottom.particles().v(0) = on_mesh.particles().v(0) = V(0.3, 0.17, 0);
  double worst = 0;
  for (int k = 0; k < 4000; ++k) {
    on_bottom.step();
    on_mesh.step();
    const Load lm = load_on(on_mesh), la = load_on(on_bottom);
    worst = std::max(worst, (lm.force - la.force).norm() / la.force.norm());
  }
  const V travelled = on_mesh.particles().x(0) - V(-0.01, -0.004, 0);
  CHECK(travelled.head<2>().norm() > 0.01);  // across some 20 edges
  CHECK(worst < 1e-9);
  CHECK((on_mesh.particles().x(0) - V(0, 0, z0) - on_bottom.particles().x(0)).norm() < 1e-12);
  CHECK((on_mesh.particles().w(0) - on_bottom.particles().w(0)).norm() < 1e-9 * on_bottom.particles().w(0).norm());
}

TEST_CASE("an element in a corner of a triangulated box feels what it feels in the analytic box", "[mesh_wall]") {
  Scene box = test::scene_from(test::base_scene(kContactEffects, "flask: {shape: box, width_m: 0.04, depth_m: 0.03}\n"));
  Scene big = test::scene_from(test::base_scene(kContactEffects, "flask: {radius_m: 0.05}\n"));
  // The corner of the box's bottom with its -x and -y sides, as 3 triangulated squares facing in,
  // built at a corner point c in the middle of the wider flask.
  const V c(-0.01, -0.012, 0.03);
  SurfaceMesh corner = plane_grid(3, 0.02, 0, c);  // bottom, facing +z
  // The sides: (u, v, 0) -> (0, u, v) and (u, 0, v). A triangle acts on both of its sides: which
  // way it faces does not matter to the contact.
  SurfaceMesh side_x = plane_grid(3, 0.02, 0);
  for (V& x : side_x.vertices) x = c + V(0, x.x(), x.y());
  SurfaceMesh side_y = plane_grid(3, 0.02, 0);
  for (V& x : side_y.vertices) x = c + V(x.x(), 0, x.y());
  append(corner, side_x);
  append(corner, side_y);
  big.patterns.push_back(pattern_of(corner));
  const double R = box.classes[2].diameter_m / 2;
  const V in_corner(R - 3e-5, R - 5e-5, R - 2e-5);  // from the corner: into all three walls
  const V v(-0.02, 0.01, -0.05), w(1, 2, -3);
  Particles a, b;
  test::place(a, box, 2, V(-0.02, -0.015, 0) + in_corner, v);
  test::place(b, big, 2, c + in_corner, v);
  a.w(0) = b.w(0) = w;
  Simulation analytic(box, a), meshed(big, b);
  check_equal(load_on(meshed), load_on(analytic), 1e-12);
  for (int k = 0; k < 5; ++k) {
    analytic.step();
    meshed.step();
  }
  check_equal(load_on(meshed), load_on(analytic), 1e-12);
  // The loads land on the mesh: three triangles touched, their normal loads the three walls'.
  std::vector<double> load_N;
  std::vector<int> contacts;
  meshed.triangle_loads(load_N, contacts);
  int touched = 0;
  double total = 0;
  for (std::size_t t = 0; t < contacts.size(); ++t) touched += contacts[t], total += load_N[t];
  CHECK(touched == 3);
  const WallLoads& l = analytic.loads();
  CHECK(total == Approx(l.bottom_N + l.side_N).epsilon(1e-12));
}

TEST_CASE("a pattern carried by the plate presses as the plate does, and loads it", "[mesh_wall]") {
  // The pattern: a triangulated plane 10 mm below the plate's face, moving with it; against the
  // analytic plate 10 mm lower, at the same speed.
  Scene plain = test::scene_from(test::base_scene(kContactEffects, "flask: {radius_m: 0.05}\n"));
  Scene carried = plain;
  Pattern p = pattern_of(plane_grid(4, 0.04, -0.01, V(-0.02, -0.02, 0)));
  p.motion = Pattern::Motion::kWithPlate;
  carried.patterns.push_back(p);
  const double R = plain.classes[2].diameter_m / 2, z = 0.05;
  Particles a, b;
  test::place(a, plain, 2, V(0.003, 0.001, z));
  test::place(b, carried, 2, V(0.003, 0.001, z));
  Simulation analytic(plain, a), meshed(carried, b);
  analytic.plate().present = meshed.plate().present = true;
  analytic.plate().vz_m_per_s = meshed.plate().vz_m_per_s = -0.05;
  analytic.plate().z_m = z + R - 3e-5;
  meshed.plate().z_m = analytic.plate().z_m + 0.01;
  for (int k = 0; k < 3; ++k) {
    analytic.step();
    meshed.step();
  }
  check_equal(load_on(meshed), load_on(analytic), 1e-12);  // the dash-pot sees the plate's speed
  CHECK(meshed.loads().plate_N == Approx(analytic.loads().plate_N).epsilon(1e-12));
  CHECK(meshed.mesh_forces_N()[0].z() == Approx(analytic.loads().plate_N).epsilon(1e-12));
  // Without the plate, the carried pattern is not there.
  meshed.plate().present = false;
  meshed.step();
  CHECK(V(meshed.particles().force.data()).norm() == 0);
}

TEST_CASE("elastic elements bouncing on a pattern's faces, edges and corners conserve energy", "[mesh_wall][hard][surface_file]") {
  // Undamped and frictionless, velocity Verlet at t_c / 50: kinetic + gravitational + the elastic
  // energy of every contact (the flask's walls and the pattern's, counted as the kernel counts
  // them) must stay constant. A contact counted twice at an edge, or lost between two triangles,
  // would put energy in or take it out at each crossing.
  Scene s = test::scene_from(test::base_scene("hcss, gravity",
      "flask: {shape: box, width_m: 0.1, depth_m: 0.06}\n"
      "time_step: {integrator: velocity_verlet, adaptive: false, fraction_of_contact_time: 0.02}\n"));
  s.patterns.push_back(pattern_of(read_surface_mesh(test::example("patterns/step.stl"))));
  for (V& x : s.patterns[0].mesh.vertices) x *= 1e-3;  // mm
  Particles p;
  // Thrown at the upper step's ridge (x = 17.5 mm, z = 24 mm), its corner, the riser and a face.
  test::place(p, s, 2, V(0.020, 0.0, 0.030), V(-0.2, 0.05, -0.3));
  test::place(p, s, 3, V(0.016, 0.016, 0.032), V(0.1, 0.1, -0.2));
  test::place(p, s, 1, V(0.030, -0.010, 0.020), V(-0.3, 0.0, 0.0));
  test::place(p, s, 2, V(-0.005, 0.005, 0.035), V(0.0, -0.1, -0.4));
  Simulation sim(s, p);
  const double g = s.gravity_m_per_s2;
  const auto energy = [&] {
    const Particles& q = sim.particles();
    const ContactTable& t = sim.contact_table();
    double e = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double R = q.radius[i];
      const HcssPair& wall = t.wall[q.cls[i]].hcss;
      e += 0.5 * q.mass[i] * q.v(i).squaredNorm() + 0.5 / q.inv_inertia[i] * q.w(i).squaredNorm() + q.mass[i] * g * q.x(i).z();
      for (const AnalyticWall& w : sim.walls().walls)
        if (w.present) e += hcss_energy(wall, wall_contact(w, q.x(i), R).delta);
      MeshContact c[8];
      const int n = sim.meshes()[0].contacts(q.x(i), R, c, 8);
      for (int k = 0; k < n; ++k) e += hcss_energy(wall, R - c[k].distance_m);
      for (std::size_t j = i + 1; j < q.size(); ++j)
        e += hcss_energy(t.between(q.cls[i], q.cls[j]).hcss, R + q.radius[j] - (q.x(i) - q.x(j)).norm());
    }
    return e;
  };
  const double e0 = energy();
  double worst = 0;
  long on_pattern = 0;
  std::vector<double> load_N;
  std::vector<int> contacts;
  for (long k = 0; k < 200000; ++k) {  // 0.2 s
    sim.step();
    if (k % 10 != 0) continue;
    worst = std::max(worst, std::abs(energy() - e0) / e0);
    sim.triangle_loads(load_N, contacts);
    for (int c : contacts) on_pattern += c;
  }
  INFO("max relative energy error " << worst << ", " << on_pattern << " contacts with the pattern sampled");
  REQUIRE(on_pattern > 100);  // they did hit the pattern, some 30 times
  CHECK(worst < 1e-4);
}

TEST_CASE("an element's candidate triangles give the contacts the grid gives while it stays within the margin", "[mesh_wall][surface_file]") {
  // The step pattern (faces, ridges, corners, 2.5 mm triangles) in a grid of 5 mm reach with a
  // 1 mm margin: spheres of 3 mm reach listed at random points around it, then met at random points
  // up to the margin away, find the same contacts, bit for bit, as the grid's own look-up there.
  SurfaceMesh mesh = read_surface_mesh(test::example("patterns/step.stl"));
  for (V& x : mesh.vertices) x *= 1e-3;  // mm
  const double reach = 3e-3, margin = 1e-3;
  MeshWall wall(mesh, reach + margin + 1e-3);
  wall.offset_m = V(0.001, -0.002, 0.0005);  // a mesh moved off its own frame
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::AlignedBox3d box = box_of(mesh);
  const V lo = box.min(), hi = box.max();
  int met = 0;
  for (int k = 0; k < 3000; ++k) {
    const V at = wall.offset_m + (lo + hi) / 2 + 0.5 * (hi - lo + V::Constant(4e-3)).cwiseProduct(V(u(rng), u(rng), u(rng)));
    std::vector<int> near;
    wall.candidates(at, reach, margin, near);
    REQUIRE(std::is_sorted(near.begin(), near.end()));
    V step(u(rng), u(rng), u(rng));
    const V x = at + (0.999 * margin * std::abs(u(rng)) / step.norm()) * step;
    MeshContact by_grid[8], by_list[8];
    const int n = wall.contacts(x, reach, by_grid, 8);
    REQUIRE(wall.contacts(x, reach, near.data(), static_cast<int>(near.size()), by_list, 8) == n);
    for (int c = 0; c < n; ++c) {
      CHECK(by_list[c].triangle == by_grid[c].triangle);
      CHECK(by_list[c].feature_id == by_grid[c].feature_id);
      CHECK(by_list[c].distance_m == by_grid[c].distance_m);
      CHECK(by_list[c].normal == by_grid[c].normal);
    }
    met += n > 0;
  }
  CHECK(met > 300);  // most points are near the surface, not in the air around it
}

TEST_CASE("a rank's share of a pattern meets, near its column, the contacts of the whole pattern", "[mesh_wall][surface_file]") {
  // The step pattern cut to the triangles over x < 0, y < 0 (a quarter; what a rank of several holds,
  // Simulation::cut_meshes): each kept triangle knows its number in the whole mesh, and spheres of
  // 3 mm reach within that quarter, 3 mm from its faces, find the whole mesh's contacts bit for bit.
  SurfaceMesh mesh = read_surface_mesh(test::example("patterns/step.stl"));
  for (V& x : mesh.vertices) x *= 1e-3;  // mm
  const double reach = 3e-3;
  const Eigen::AlignedBox2d quarter(Eigen::Vector2d(-1, -1), Eigen::Vector2d(0, 0));
  const MeshWall whole(mesh, reach), share(mesh, reach, quarter);
  // The triangles whose box meets the quarter, in the whole mesh's order.
  std::vector<int> over;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    Eigen::AlignedBox2d box(mesh.vertices[mesh.triangles[t][0]].head<2>());
    box.extend(mesh.vertices[mesh.triangles[t][1]].head<2>()).extend(mesh.vertices[mesh.triangles[t][2]].head<2>());
    if (box.intersects(quarter)) over.push_back(static_cast<int>(t));
  }
  REQUIRE(share.triangles().size() == over.size());
  CHECK(over.size() < whole.triangles().size() / 2);
  for (std::size_t t = 0; t < over.size(); ++t) {
    CHECK(share.triangles()[t].id == over[t]);
    CHECK(share.triangles()[t].a == whole.triangles()[over[t]].a);
  }
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  const Eigen::AlignedBox3d box = box_of(mesh);
  const V lo = box.min(), hi = box.max();
  int met = 0;
  for (int k = 0; k < 3000; ++k) {
    const V x((lo.x() - reach) * u(rng) - reach, (lo.y() - reach) * u(rng) - reach,
              lo.z() - reach + u(rng) * (hi.z() - lo.z() + 2 * reach));
    MeshContact in_whole[8], in_share[8];
    const int n = whole.contacts(x, reach, in_whole, 8);
    REQUIRE(share.contacts(x, reach, in_share, 8) == n);
    for (int c = 0; c < n; ++c) {
      CHECK(share.triangles()[in_share[c].triangle].id == in_whole[c].triangle);
      CHECK(in_share[c].feature == in_whole[c].feature);
      CHECK(in_share[c].distance_m == in_whole[c].distance_m);
      CHECK(in_share[c].normal == in_whole[c].normal);
    }
    met += n > 0;
  }
  CHECK(met > 300);
  // A share over none of the pattern holds nothing and meets nothing.
  const MeshWall none(mesh, reach, Eigen::AlignedBox2d(Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 2)));
  CHECK(none.triangles().empty());
  MeshContact c[8];
  CHECK(none.contacts((lo + hi) / 2, reach, c, 8) == 0);
}
