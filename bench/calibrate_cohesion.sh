#!/usr/bin/env bash
# Cohesion calibration (docs/calibration.md): the void fraction after the free-fall fill of the main
# job as a function of the cohesion strength, for seeds 1-3. The paper: "around 0.6 before squeeze
# molding". Writes bench/calibration.md. Usage: bench/calibrate_cohesion.sh [build dir]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
gsdem=${1:-$root/build}/bin/gsdem
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
out=$here/calibration.md
{
  echo "# Cohesion calibration: void fraction after the fill"
  echo
  echo "- scene: examples/squeeze-650.yaml (#650, 942 elements), fill phase only; \`bench/calibrate_cohesion.sh\`"
  echo "- commit $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown), $(date -u '+%Y-%m-%d %H:%M') UTC"
  echo
  echo "| cohesion_strength_N_per_m | pull of two 5.07 mm elements / their weight | seed 1 | seed 2 | seed 3 | mean |"
  echo "| --- | --- | --- | --- | --- | --- |"
} > "$out"
for c in 0 40 80 160 320 640; do
  effects='[hcss, damping, friction, cohesion, gravity]'
  [ "$c" = 0 ] && effects='[hcss, damping, friction, gravity]'
  vals=()
  for seed in 1 2 3; do
    "$gsdem" run "$root/examples/squeeze-650.yaml" -o "$work/c$c-$seed" --overwrite --quiet --threads 1 \
      --set "phases=[{type: fill, min_time_s: 0.25, max_time_s: 0.6, kinetic_energy_per_element_J: 1.0e-8}]" \
      --set "material.cohesion_strength_N_per_m=$c" --set "effects=$effects" --set seed=$seed \
      --set output.particles=false --set output.walls=false > /dev/null &
  done
  wait
  for seed in 1 2 3; do
    vals+=("$(python3 -c "import json; print(json.load(open('$work/c$c-$seed/run.json'))['void_fraction_after_fill'])")")
  done
  python3 - "$c" "${vals[@]}" >> "$out" <<'PY'
import math, sys
c = float(sys.argv[1]); v = [float(x) for x in sys.argv[2:]]
m = 2185 * math.pi / 6 * 5.07e-3 ** 3
ratio = c * (5.07e-3 / 4) / (m * 9.81)
print(f"| {c:g} | {ratio:.0f} | " + " | ".join(f"{x:.3f}" for x in v) + f" | {sum(v) / len(v):.3f} |")
PY
  echo "strength $c: ${vals[*]}"
done
cat "$out"
