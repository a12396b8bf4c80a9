#!/usr/bin/env bash
# Calibrates the bentonite cohesion of every scene in the paper's studies (examples/studies/) to a
# fill void fraction of 0.60 (docs/calibration.md): gsdem calibrate per scene, seeds 1-5 (the seeds
# of the studies: a fill's void varies by about 0.006 from seed to seed, so the mean of three would
# miss the tolerance by chance). Writes docs/calibration/NAME.json (every strength tried) and
# docs/calibration/results.md, and the strength into the example of each scene calibrated without
# overrides. Resumable (the fill runs stay in out/calibrate/).
# Usage: scripts/calibrate_scenes.sh [build dir]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
gsdem=${1:-$root/build}/bin/gsdem
docs=$root/docs/calibration
mkdir -p "$docs"
# name | scene | overrides | more options. Silica's fill void flattens out at about 0.59 beyond
# 640 N/m, with a seed spread (0.008-0.017) above the default tolerance of 0.005: a search to 0.005
# would chase noise up to 2560 N/m. It is calibrated to the paper's "around 0.6" as 0.60 +- 0.01.
scenes=(
  "650-942|squeeze-650.yaml|"
  "650-2029|squeeze-650-2029.yaml|"
  "650-3181|squeeze-650-3181.yaml|"
  "650-3181-identified|squeeze-650-3181.yaml|sand.table=identified"
  "650-2029-per-diameter|squeeze-650-2029.yaml|sand.stiffness_from_elements=942"
  "650-3181-per-diameter|squeeze-650-3181.yaml|sand.stiffness_from_elements=942"
  "silica-1017|squeeze-silica-1017.yaml||--tolerance 0.01"
  "950-3007|squeeze-950-3007.yaml|"
  "M650-961|squeeze-M650-961.yaml|"
  "M950-2998|squeeze-M950-2998.yaml|"
)
for entry in "${scenes[@]}"; do
  IFS='|' read -r name scene set more <<< "$entry"
  args=("$root/examples/$scene" -o "$root/out/calibrate/$name" --seeds 5)
  [ -n "$set" ] && args+=(--set "$set")
  [ -n "$more" ] && read -ra extra <<< "$more" && args+=("${extra[@]}")
  echo "== $name"
  "$gsdem" calibrate "${args[@]}" || echo "$name: not calibrated (see above)"
  cp "$root/out/calibrate/$name/calibration.json" "$docs/$name.json"
  # The example carries its own scene's strength; a row with overrides only reports its own.
  [ -z "$set" ] && python3 - "$docs/$name.json" "$root/examples/$scene" <<'PY'
import json, re, sys
strength = json.load(open(sys.argv[1]))["cohesion_strength_N_per_m"]
text = open(sys.argv[2]).read()
new, n = re.subn(r"(cohesion_strength_N_per_m: *)[0-9.eE+-]+", r"\g<1>%g" % strength, text, count=1)
if n != 1:
    sys.exit("%s: no cohesion_strength_N_per_m to set" % sys.argv[2])
open(sys.argv[2], "w").write(new)
PY
done
{
  echo "# Cohesion calibrated to a fill void fraction of 0.60"
  echo
  cost=$(python3 - "$root/out/calibrate" "${scenes[@]}" <<'PY'
import glob, json, sys
runs = [r for e in sys.argv[2:] for r in glob.glob("%s/%s/strength-*/seed-*/run.json" % (sys.argv[1], e.split("|")[0]))]
cpu = sum(json.load(open(r)).get("cpu_time_s", 0) for r in runs)
print("%d fill runs, %.0f CPU minutes in all" % (len(runs), cpu / 60))
PY
)
  echo "\`scripts/calibrate_scenes.sh\`, commit $(git -C "$root" rev-parse --short HEAD), $(date -u '+%Y-%m-%d'): $cost."
  echo
  echo "| scene | overrides | cohesion_strength_N_per_m | fill void (mean of seeds 1-5) | sd | tolerance | strengths tried | by the probe's mean surface |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
  for entry in "${scenes[@]}"; do
    IFS='|' read -r name scene set more <<< "$entry"
    python3 - "$docs/$name.json" "$scene" "$set" "$root/out/calibrate/$name" <<'PY'
import glob, json, sys
j = json.load(open(sys.argv[1]))
# The same fills measured by a point probe's mean surface (docs/physics.md): beside, for scale.
runs = glob.glob("%s/strength-%g/seed-*/run.json" % (sys.argv[4], j["cohesion_strength_N_per_m"]))
probe = [json.load(open(r))["void_fraction_after_fill_by_mean_surface"] for r in runs]
tried = ", ".join(f"{t['cohesion_strength_N_per_m']:g}" for t in j["tried"])
ok = "" if j["converged"] else " (not within %g)" % j["tolerance"]
print(f"| {sys.argv[2]} | {sys.argv[3] or '-'} | {j['cohesion_strength_N_per_m']:g} | {j['fill_void_mean']:.4f}{ok} | {j['fill_void_sd']:.4f} | {j['tolerance']:g} | {tried} | {sum(probe) / len(probe):.3f} |")
PY
  done
} > "$docs/results.md"
cat "$docs/results.md"
