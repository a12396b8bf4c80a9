#!/usr/bin/env bash
# The dense bed's cost against the element count: the paper's whole squeeze (fill to rest, squeeze
# to 0.98 MPa, hold) in bench/scale.sh's widened flask, for 942, 10^4 and 10^5 elements of the same
# sizes. Per phase: steps, the cost per element-step (run.json's phase throughput), and the
# contacts per element at its end: the squeeze and the hold are the dense beds, 4-6 contacts per
# element, where bench/scale.sh's falling fill has 0.16. Two threads (bench/dense_scale.md), or
# THREADS=1, one pinned to a core: the cost per core, without the second core's caches
# (bench/dense_scale-1-thread.md).
# REPS rounds (1 by default) run the counts in turn and keep each phase's best: on a shared
# machine a slow spell of a few minutes otherwise lands on one count only and moves the ratios.
# Usage: [COUNTS="942 10000 100000"] [THREADS=2] [REPS=1] bench/dense_scale.sh [build dir]
#        (about 15 minutes a round on two threads, 30 on one)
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
for rep in $(seq "${REPS:-1}"); do
for n in ${COUNTS:-942 10000 100000}; do
  widened_flask "$n"
  echo "$n elements (${widened[*]}), round $rep"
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
done
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
python3 - "$work/rows" "$md" "$commit" "$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)" "$threads" <<'PY'
import datetime, sys
rows_path, md, commit, cpu, threads = sys.argv[1:]
rows = [l.split() for l in open(rows_path)]
# Each (count, phase) once, in the order first run; its runs' costs (a thread count's run is the
# same bit for bit, so only the time differs between rounds).
runs = {}
for n, phase, steps, ns, contacts, ended, void in rows:
    runs.setdefault((n, phase), [steps, [], contacts, ended, void])[1].append(float(ns))
reps = max(len(r[1]) for r in runs.values())
L = ["# The dense bed's cost against the element count", "",
     f"- date {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC, commit {commit}, {cpu}, {'1 thread pinned to a core' if threads == '1' else threads + ' threads'}",
     f"- command: `{'THREADS=1 ' if threads == '1' else ''}{'REPS=%d ' % reps if reps > 1 else ''}bench/dense_scale.sh` (examples/squeeze-650.yaml, the whole squeeze, in bench/scale.sh's widened",
     "  flask; no snapshots; ns per element-step: the phase's wall time over its element-steps" +
     (f"; the best and the slowest of {reps} rounds, the counts in turn)" if reps > 1 else ")"), "",
     "| elements | phase | steps | ns per element-step | slowest | contacts per element at its end | ended by | final void fraction |",
     "| --- | --- | --- | --- | --- | --- | --- | --- |"]
for (n, phase), (steps, ns, contacts, ended, void) in runs.items():
    L.append(f"| {n} | {phase} | {steps} | {min(ns):.1f} | {max(ns):.1f} | {float(contacts):.2f} | {ended.replace('_', ' ')} | {float(void):.4f} |")
best = {key: min(r[1]) for key, r in runs.items()}
if ("10000", "squeeze") in best and ("100000", "squeeze") in best:
    L += ["", f"The squeeze at 10^5 over 10^4, per element-step: {best[('100000', 'squeeze')] / best[('10000', 'squeeze')]:.2f}"]
open(md, "w").write("\n".join(L) + "\n")
print("\n".join(L))
PY
