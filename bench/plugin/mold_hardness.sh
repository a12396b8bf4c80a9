#!/usr/bin/env bash
# Mold Hardness on whole molds, with its defaults: examples/squeeze-650.yaml (a cylinder flask:
# every wall) and examples/pattern-step.yaml (a box with the step pattern: the pattern), each run
# once here and measured at its last output. Targets: under 5 s and under 10 s on this machine.
# Writes bench/plugin/mold_hardness.md (machine, threads, commit, figures).
#   bench/plugin/mold_hardness.sh [BUILD_DIR]      (about 2 minutes: the runs)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
plugin=$(find "$build/lib" -name GreenSand.so | head -n 1)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for scene in squeeze-650 pattern-step; do
  "$build/bin/gsdem" run "$root/examples/$scene.yaml" -o "$work/$scene" --quiet
done
report="$here/mold_hardness.md"
{
  echo "# Mold Hardness on whole molds"
  echo
  echo "Produced by bench/plugin/mold_hardness.sh on $(date -u '+%Y-%m-%d %H:%M UTC'), commit $(git -C "$root" rev-parse --short HEAD)."
  echo
  echo "| | |"
  echo "|---|---|"
  echo "| machine | $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores |"
  echo "| threads | ${OMP_NUM_THREADS:-$(nproc)} OpenMP threads |"
  echo "| load average at start | $(cut -d' ' -f1-3 /proc/loadavg) |"
  echo "| filter | Mold Hardness with its defaults, given the run reader's particles (the walls read from their time): layer 5 mm, spacing 5/12 mm, cells cut to 10 mm, Wall: the patterns when there are any, else every wall |"
  echo "| targets | squeeze-650 under 5 s, pattern-step under 10 s |"
  echo
} > "$report"
pvpython "$here/mold_hardness.py" "$plugin" "$report" "$work/squeeze-650" "$work/pattern-step" 2>&1 | grep -v "^$" || true
cat "$report"
