#!/usr/bin/env bash
# The core library and its tests without ParaView: a build tree configured with ParaView hidden from
# CMake (-DGSDEM_WITH_VTK=OFF), the core's tests built and run there (their hard cases run in the
# full build), and nothing of VTK linked into them.
# Usage: core_alone.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1 build=$2
rm -rf "$build"
mkdir -p "$build"
log=$build/core_alone.log
step() { echo "core_alone: $*"; "$@" >>"$log" 2>&1 || { tail -n 40 "$log"; echo "core_alone: failed: $*"; exit 1; }; }
# ccache's cache of the full build beside it (CMakeLists.txt): the core's objects are not compiled again.
step cmake -S "$src" -B "$build" -DGSDEM_WITH_VTK=OFF -DCMAKE_DISABLE_FIND_PACKAGE_ParaView=ON \
  -DGSDEM_CCACHE_DIR="$(dirname "$build")/ccache"
step cmake --build "$build" -j2
[ -x "$build/bin/gsdem" ] && { echo "core_alone: the program was built without VTK"; exit 1; }
if ldd "$build/bin/gsdem_core_tests" | grep -i vtk; then echo "core_alone: the core's tests link VTK"; exit 1; fi
step ctest --test-dir "$build" -LE hard -j2 --output-on-failure
grep -E "tests passed|tests failed" "$log" | tail -n 1
