// Starting a run from a saved packing: the particles of one snapshot of an earlier run (a
// particles_NNNNNN.vtp, or the .pvtp index of its pieces from a run on several ranks; a
// particles.pvd whose last entry is taken, or a run directory), so one
// free-fall fill serves many squeeze studies (`insertion: {from: out/fill}`, docs/scene.md).
// Kept: id, class, position, velocity, angular velocity, layer, initial position. Not kept: the
// tangential springs of the contacts (they start at zero and rebuild within a few steps of sliding).
#pragma once
#include <string>
#include <vector>

#include "scene/psd.hpp"
#include "scene/scene.hpp"
#include "step/particles.hpp"

namespace gsdem {

// The .vtp a path names: itself, the last entry of a .pvd, or DIR/particles.pvd's last entry.
std::string snapshot_file(const std::string& path);

// Reads the particles of a snapshot written by gsdem with the same element table. Throws
// std::runtime_error naming the file and what is wrong (missing array, a class or radius that is
// not this scene's).
Particles read_particles_snapshot(const std::string& path, const std::vector<ElementClass>& classes,
                                  double density_kg_per_m3);

// The packing a scene's insertion.from names, for that scene's element table and density; a
// failure is a SceneError naming the scene and the key.
Particles read_start_packing(const Scene& scene);
// Where a run of the scene starts: insertion.from's packing, or the core's initial_packing.
Particles start_packing(const Scene& scene);

}  // namespace gsdem
