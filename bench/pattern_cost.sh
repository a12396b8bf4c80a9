#!/usr/bin/env bash
# What a pattern costs: examples/pattern-step.yaml (the step pattern of 3272 triangles in a
# 100 x 60 mm box, 2700 elements, fill + squeeze to 0.98 MPa + hold) against the same scene
# without the pattern, runs taking turns. Per run and phase: steps, wall time, ns per
# element-step; the contacts with the pattern at the end. Two threads. Writes bench/pattern_cost.md.
# Usage: bench/pattern_cost.sh [build dir]   (REPS=2: about 8 minutes)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
gsdem=${1:-$root/build}/bin/gsdem
reps=${REPS:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
common=(--threads 2 --quiet --overwrite --set output.particles=false --set output.checkpoint_every_s=0)
for rep in $(seq "$reps"); do
  echo "with the pattern, run $rep of $reps"
  "$gsdem" run "$root/examples/pattern-step.yaml" -o "$work/with-$rep" "${common[@]}" > /dev/null
  echo "without the pattern, run $rep of $reps"
  "$gsdem" run "$root/examples/pattern-step.yaml" -o "$work/without-$rep" "${common[@]}" --set 'patterns=[]' > /dev/null
done
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
python3 - "$work" "$reps" "$here/pattern_cost.md" "$commit" "$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)" <<'PY'
import datetime, json, os, sys
work, reps, md, commit, cpu = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5]
L = ["# What a pattern costs", "",
     f"- date {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC, commit {commit}, {cpu}, 2 threads",
     "- scene: examples/pattern-step.yaml (2700 elements, 100 x 60 mm box, the step pattern: 3272 triangles of",
     "  at most 2.5 mm), and the same with `--set 'patterns=[]'`; no particle snapshots, no checkpoints",
     "- command: `bench/pattern_cost.sh` (REPS=%d, the two taking turns)" % reps, "",
     "| run | phase | steps | wall s | ns per element-step | final void | final plate z mm |",
     "| --- | --- | --- | --- | --- | --- | --- |"]
best = {}
for rep in range(1, reps + 1):
    for kind in ("with", "without"):
        j = json.load(open(os.path.join(work, f"{kind}-{rep}", "run.json")))
        n = j["element_count"]
        for ph in j["phases"]:
            ns = 1e9 * ph["wall_s"] / max(1, ph["steps"] * n)
            best[(kind, ph["type"])] = min(best.get((kind, ph["type"]), ns), ns)
            L.append(f"| {kind} the pattern, {rep} | {ph['type']} | {ph['steps']} | {ph['wall_s']:.1f} | {ns:.0f} | "
                     f"{j['final']['void_fraction']:.4f} | {1e3 * j['final']['plate_z_m']:.1f} |")
L += ["", "Best ns per element-step, with the pattern over without:", ""]
for phase in ("fill", "squeeze", "hold"):
    if ("with", phase) in best and ("without", phase) in best:
        L.append(f"- {phase}: {best[('with', phase)]:.0f} / {best[('without', phase)]:.0f} = "
                 f"{best[('with', phase)] / best[('without', phase)]:.2f}")
open(md, "w").write("\n".join(L) + "\n")
print("\n".join(L))
PY
