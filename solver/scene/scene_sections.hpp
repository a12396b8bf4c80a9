// The sections of a scene file that take more than a few lines to read, each in its own file;
// parse_scene (scene.cpp) reads the rest and calls these in the file's order. Each reads its
// section through `top` (so its record joins the resolved echo), validates it, fills `s`.
#pragma once
#include "scene/scene.hpp"
#include "scene/yaml_reader.hpp"

namespace gsdem {

// A path a scene file names (a sieve file, a packing to start from, a Catalyst script): a relative
// one is found beside the scene file. Made absolute, so the resolved echo (a run's scene.yaml, in
// another folder) still finds it.
std::string beside_scene(const Scene& s, const std::string& path);

// sand: the preset or sieve file, the element table (the paper's or identified, eq. 4-6), its
// element law, the stiffness per diameter from another count's table (scene_sand.cpp).
void read_sand(MapReader& top, Scene& s);
// insertion: the height elements are inserted below, a saved packing to start from, elements
// placed by hand (scene_insertion.cpp). Needs the sand and the flask.
void read_insertion(MapReader& top, Scene& s);
// After the whole file: elements placed by hand must not start with their cores inside each other.
void check_placed_cores(MapReader& top, const Scene& s);
// patterns: surfaces read from STL files, fixed, carried by the plate or moving, checked to be
// inside the flask and closed where they do not lie on it (scene_patterns.cpp). Needs the flask.
void read_patterns(MapReader& top, Scene& s);
// A pattern moving at its velocity stays in the flask until the phases' end (their max_time_s):
// refused otherwise, with where it leaves. (Read once the phases are.)
void check_moving_patterns(MapReader& top, const Scene& s);
// phases: fill, squeeze, hold, release, in an order that makes sense (scene_phases.cpp).
void read_phases(MapReader& top, Scene& s);

}  // namespace gsdem
