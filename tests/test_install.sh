#!/usr/bin/env bash
# cmake --install into a fresh folder: the program runs from there (its libraries found through its
# RPATH), checks an installed example, and the plugin and the pipelines are where the README says.
# Usage: test_install.sh BUILD_DIR PREFIX [with-plugin]
set -euo pipefail
build=$1 prefix=$2
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" > "$prefix.log"
"$prefix/bin/gsdem" --version
"$prefix/bin/gsdem" check "$prefix/share/gsdem/examples/squeeze-650.yaml" > /dev/null
test -f "$prefix/share/gsdem/pipelines/figures/study_figures.py"
test -f "$prefix/share/gsdem/examples/studies/sands.yaml"
# The Catalyst module is loaded from PREFIX/lib when a run asks for it: a short run with a script.
if [ -f "$prefix/lib/libgsdem_catalyst.so" ]; then
  run=$prefix/run-catalyst
  GSDEM_CATALYST_EVERY=10 GSDEM_CATALYST_CSV=$run/insitu.csv "$prefix/bin/gsdem" run \
    "$prefix/share/gsdem/examples/two-sphere-impact.yaml" -o "$run" --quiet \
    --catalyst "$prefix/share/gsdem/pipelines/catalyst/history_csv.py"
  [ "$(wc -l < "$run/insitu.csv")" -gt 2 ] || { echo "the installed Catalyst module wrote no rows"; exit 1; }
fi
# The Python module, from PREFIX/lib/python3/dist-packages.
if [ -d "$prefix/lib/python3/dist-packages/gsdem" ]; then
  PYTHONPATH=$prefix/lib/python3/dist-packages python3 -c "
import gsdem
s = gsdem.Scene.load('$prefix/share/gsdem/examples/two-sphere-impact.yaml')
sim = gsdem.Simulation(s, threads=1)
sim.advance(steps=10)
assert sim.steps == 10, sim.steps"
fi
if [ "${3:-}" = with-plugin ]; then
  test -f "$prefix/lib/paraview-5.11/plugins/GreenSand/GreenSand.so"
fi
echo "installed and runs from $prefix"
