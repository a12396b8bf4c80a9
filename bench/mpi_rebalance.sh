#!/usr/bin/env bash
# Rebalancing against a slow rank: the dense squeeze stretch of bench/mpi.sh (dense_stretch.sh) on
# 2 ranks x 1 thread, each rank bound to a core of its own, in three cases taken in turn, REPS times:
#   even       nothing else runs;
#   busy       core 1 is shared with a busy process, so its rank gets about half of the core's time;
#   rebalanced the same, with --rebalance EVERY, which compares the ranks' CPU time per step cost: a
#              time-sliced rank costs no more while it runs, and no column should move.
# Per case: the stretch's wall time (best and median), the slowest rank's stepping time over the
# mean, the rebalances made and each rank's elements at the end (run.json's `ranks`).
# Writes bench/mpi_rebalance.md.
# Usage: [COUNTS="10000 100000"] [REPS=3] [EVERY=200] bench/mpi_rebalance.sh [build dir]   (about 5 minutes)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
gsdem=${1:-$root/build}/bin/gsdem
work=$(mktemp -d)
hog=
trap '[ -n "$hog" ] && kill "$hog" 2> /dev/null; rm -rf "$work"' EXIT
. "$here/widened_flask.sh"
. "$here/dense_stretch.sh"
mpirun=(mpirun --oversubscribe --bind-to core --map-by core)
[ "$(id -u)" = 0 ] && mpirun+=(--allow-run-as-root)
quiet=(--quiet --set output.particles=false --set output.walls=false --set output.checkpoint_every_s=0)
every=${EVERY:-200}
: > "$work/rows"
for n in ${COUNTS:-10000 100000}; do
  echo "$n elements: the fill"
  dense_stretch "$gsdem" "$n" "$work"
  for rep in $(seq "${REPS:-3}"); do
    for case in even busy rebalanced; do
      extra=()
      if [ "$case" != even ]; then
        taskset -c 1 bash -c 'while :; do :; done' &
        hog=$!
      fi
      [ "$case" = rebalanced ] && extra=(--rebalance "$every")
      OMP_NUM_THREADS=1 "${mpirun[@]}" -np 2 "$gsdem" run "$work/stretch.yaml" -o "$work/$case" --threads 1 \
        --overwrite "${quiet[@]}" "${widened[@]}" "${extra[@]}" > /dev/null 2>&1
      if [ -n "$hog" ]; then
        kill "$hog"
        wait "$hog" 2> /dev/null || true
        hog=
      fi
      python3 - "$n" "$case" "$work/$case" >> "$work/rows" <<'PY'
import json, sys
n, case, d = sys.argv[1:]
run = json.load(open(d + "/run.json"))
r = run["ranks"]
print(n, case, run["phases"][0]["steps"], run["phases"][0]["wall_s"], r["slowest_stepping_over_mean"],
      len(r["rebalances"]), "/".join(str(e) for e in r["elements"]))
PY
      tail -n 1 "$work/rows"
    done
  done
done
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
python3 - "$work/rows" "$here/mpi_rebalance.md" "$commit" "$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)" \
  "$(nproc)" "${REPS:-3}" "$every" "$(mpirun --version | head -n 1)" <<'PY'
import datetime, statistics, sys
rows_path, md, commit, cpu, cores, reps, every, mpi = sys.argv[1:]
cases = {}
for n, case, steps, wall, slowest, made, elements in (l.split() for l in open(rows_path)):
    cases.setdefault((int(n), case), []).append((float(wall), int(steps), float(slowest), int(made), elements))
L = ["# Rebalancing the ranks' columns against a slow rank", "",
     f"- date {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC, commit {commit}, {cpu}, {cores} cores, {mpi}",
     f"- command: `bench/mpi_rebalance.sh` (REPS={reps}, EVERY={every}): the dense squeeze stretch of bench/mpi.sh",
     "  (examples/squeeze-650.yaml widened to N elements, filled to rest, then 0.02 s of its squeeze) on",
     "  `mpirun --bind-to core -np 2 gsdem run ... --threads 1`; busy: core 1 shared with a busy process",
     "  (`taskset -c 1`); rebalanced: the same with `--rebalance EVERY`; the cases in turn; wall time of the",
     "  squeeze phase (run.json), best and median; the rest from run.json's `ranks` of the last repetition",
     "",
     "| elements | case | steps | best s | median s | best over busy's | slowest stepping over mean | rebalances | elements per rank |",
     "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
order = ["even", "busy", "rebalanced"]
for (n, case), runs in sorted(cases.items(), key=lambda kv: (kv[0][0], order.index(kv[0][1]))):
    walls = [w for w, *_ in runs]
    best, median = min(walls), statistics.median(walls)
    busy = min(w for w, *_ in cases[(n, "busy")])
    steps, slowest, made, elements = runs[-1][1:]
    L.append(f"| {n} | {case} | {steps} | {best:.2f} | {median:.2f} | {busy / best:.2f} | {slowest:.2f} | {made} | "
             f"{elements.replace('/', ' / ')} |")
L += ["", "\"best over busy's\": the busy case's best time over this case's. A rank sharing its core with another",
      "process is descheduled for a few milliseconds at a time, and the other rank waits for it at the next",
      "exchange whatever its share of the elements: the run is bound by the time slices, not by the work. Giving",
      "that rank fewer elements only makes the other rank's steps longer while both run. --rebalance compares",
      "the ranks' CPU time per step cost, which a time slice does not change, and so leaves these columns as they",
      "are; it moves them when a rank's elements cost more to step (a slower node, a costlier column)."]
open(md, "w").write("\n".join(L) + "\n")
print("\n".join(L))
PY
