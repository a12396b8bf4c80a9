#!/usr/bin/env bash
# How good `gsdem check`'s expected run is: for each example, the steps and wall time check
# expects (step/run_estimate.hpp) against those of the run, on the same threads, one after the
# other. Writes bench/estimate.md. Usage: bench/estimate.sh [build dir]   (about 6 minutes)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
gsdem=${1:-$root/build}/bin/gsdem
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cases=${CASES:-"squeeze-650:1 squeeze-650:2 squeeze-M650-961:2 squeeze-silica-1017:2 squeeze-650-3181:2
  squeeze-950-3007:2 ram-650:2 tiny-squeeze:2 pattern-step:2 pattern-pocket:2"}
for c in $cases; do
  name=${c%%:*} threads=${c##*:}
  echo "$name, $threads thread(s): check, then the run"
  "$gsdem" check "$root/examples/$name.yaml" --threads "$threads" > "$work/$name-$threads.check"
  "$gsdem" run "$root/examples/$name.yaml" -o "$work/$name-$threads" --threads "$threads" --quiet --overwrite \
    --set output.particles=false --set output.checkpoint_every_s=0 > /dev/null
done
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
python3 - "$work" "$here/estimate.md" "$commit" "$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)" \
  "$(nproc)" $cases <<'PY'
import datetime, json, os, re, sys
work, md, commit, cpu, cores, cases = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5], sys.argv[6:]
L = ["# gsdem check's expected run against the run", "",
     f"- date {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC, commit {commit}, {cpu}, {cores} cores",
     "- command: `bench/estimate.sh` (each example's `gsdem check --threads T`, then its run on T threads,",
     "  without particle snapshots or checkpoints)",
     "- the model: docs/performance.md \"What check expects\"", "",
     "| example | threads | simulated s expected / run | steps expected / run | ratio | wall s expected / run | ratio |",
     "| --- | --- | --- | --- | --- | --- | --- |"]
ratios = []
for c in cases:
    name, threads = c.split(":")
    text = open(os.path.join(work, f"{name}-{threads}.check")).read()
    m = re.search(r"expected: ([0-9.e+-]+) s simulated .*?, ([0-9.e+-]+) steps, about ([0-9.]+) (s|min|h) of wall", text)
    sim_s, steps, wall = float(m.group(1)), float(m.group(2)), float(m.group(3)) * {"s": 1, "min": 60, "h": 3600}[m.group(4)]
    j = json.load(open(os.path.join(work, f"{name}-{threads}", "run.json")))
    run_s = j["phases"][-1]["end_s"]
    run_steps, run_wall = sum(p["steps"] for p in j["phases"]), sum(p["wall_s"] for p in j["phases"])
    ratios.append(wall / run_wall)
    L.append(f"| {name} | {threads} | {sim_s:.3g} / {run_s:.3g} | {steps:.3g} / {run_steps} | {steps / run_steps:.2f} | "
             f"{wall:.3g} / {run_wall:.3g} | {wall / run_wall:.2f} |")
L += ["", f"Wall time expected over the run's: {min(ratios):.2f} to {max(ratios):.2f}."]
open(md, "w").write("\n".join(L) + "\n")
print("\n".join(L))
PY
