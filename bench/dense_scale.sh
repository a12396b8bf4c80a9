#!/usr/bin/env bash
# The dense bed's cost against the element count: the paper's whole squeeze (fill to rest, squeeze
# to 0.98 MPa, hold) in bench/scale.sh's widened flask, for 942, 10^4 and 10^5 elements of the same
# sizes. Per phase: steps, the cost per element-step (run.json's phase throughput), and the
# contacts per element at its end: the squeeze and the hold are the dense beds, 4-6 contacts per
# element, where bench/scale.sh's falling fill has 0.16. Two threads (bench/dense_scale.md), or
# THREADS=1, one pinned to a core: the cost per core, without the second core's caches
# (bench/dense_scale-1-thread.md).
# Usage: [COUNTS="942 10000 100000"] [THREADS=2] bench/dense_scale.sh [build dir]
#        (about 15 minutes on two threads, 30 on one)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
gsdem=${1:-$root/build}/bin/gsdem
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/widened_flask.sh"
threads=${THREADS:-2}
md=$here/dense_scale.md
pin=()
if [ "$threads" = 1 ]; then md=$here/dense_scale-1-thread.md; pin=(taskset -c 1); fi
: > "$work/rows"
for n in ${COUNTS:-942 10000 100000}; do
  widened_flask "$n"
  echo "$n elements (${widened[*]})"
  "${pin[@]}" "$gsdem" run "$root/examples/squeeze-650.yaml" -o "$work/run" --threads "$threads" --quiet --overwrite "${widened[@]}" \
    --set output.particles=false --set output.walls=false --set output.checkpoint_every_s=0 > /dev/null
  python3 - "$n" "$work/run" >> "$work/rows" <<'PY'
import csv, json, os, sys
n, d = int(sys.argv[1]), sys.argv[2]
run = json.load(open(os.path.join(d, "run.json")))
rows = list(csv.DictReader(open(os.path.join(d, "history.csv"))))
for p in run["phases"]:
    last = [r for r in rows if r["phase"] == p["type"]][-1]
    print(n, p["type"], p["steps"], 1e9 / p["particle_steps_per_s"], float(last["contacts"]) / n, p["ended_by"].replace(" ", "_"),
          run["final"]["void_fraction"])
PY
done
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
python3 - "$work/rows" "$md" "$commit" "$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)" "$threads" <<'PY'
import datetime, sys
rows_path, md, commit, cpu, threads = sys.argv[1:]
rows = [l.split() for l in open(rows_path)]
L = ["# The dense bed's cost against the element count", "",
     f"- date {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC, commit {commit}, {cpu}, {'1 thread pinned to a core' if threads == '1' else threads + ' threads'}",
     f"- command: `{'THREADS=1 ' if threads == '1' else ''}bench/dense_scale.sh` (examples/squeeze-650.yaml, the whole squeeze, in bench/scale.sh's widened",
     "  flask; no snapshots; ns per element-step: the phase's wall time over its element-steps)", "",
     "| elements | phase | steps | ns per element-step | contacts per element at its end | ended by | final void fraction |",
     "| --- | --- | --- | --- | --- | --- | --- |"]
for n, phase, steps, ns, contacts, ended, void in rows:
    L.append(f"| {n} | {phase} | {steps} | {float(ns):.1f} | {float(contacts):.2f} | {ended.replace('_', ' ')} | {float(void):.4f} |")
open(md, "w").write("\n".join(L) + "\n")
print("\n".join(L))
PY
