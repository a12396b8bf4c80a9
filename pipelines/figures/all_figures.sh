#!/usr/bin/env bash
# The paper's Fig. 5-8 from the studies up: runs examples/studies/element-counts.yaml and sands.yaml
# (what is left of them: they are resumable; about 20 minutes on 2 cores from nothing), then draws the
# figures into docs/images/ and copies the aggregates into docs/studies/.
# Usage: pipelines/figures/all_figures.sh [build dir] [out dir]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
out=${2:-$root/out/studies}
pvpython=${PVPYTHON:-pvpython}
for study in element-counts sands; do
  # A failed run is reported (and left out of its group's mean); the figures still come.
  "$build/bin/gsdem" study "$root/examples/studies/$study.yaml" -o "$out/$study" || echo "all_figures: $study: some runs failed"
done
figures=$root/pipelines/figures
"$pvpython" "$figures/study_figures.py" all "$out" "$root/docs/images"
"$root/tests/plugin/with_xvfb.sh" 150 "$pvpython" "$figures/fig8_layers.py" "$out/sands" \
  "$root/docs/images/fig8_layers.png" --plugin "$build/lib/paraview-5.11/plugins/GreenSand/GreenSand.so"
for study in element-counts sands; do
  mkdir -p "$root/docs/studies/$study"
  cp "$out/$study"/{groups.csv,runs.csv,study.json} "$root/docs/studies/$study/"
  "$pvpython" "$figures/study_figures.py" table "$out/$study" > "$root/docs/studies/$study/table.md"
done
mv "$root/docs/images/linearity.csv" "$root/docs/studies/sands/linearity.csv"
echo "figures in $root/docs/images, aggregates in $root/docs/studies"
