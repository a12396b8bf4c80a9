#!/usr/bin/env bash
# Ranks against threads on the dense squeeze: the paper's #650 bed widened to N elements
# (bench/widened_flask.sh) is filled to rest once in one process, then a stretch of its squeeze
# (0.02 s of plate travel at 0.2 m/s, about 1800 steps, every element in contact) is run from that
# packing as 1 rank x 2 threads, 2 ranks x 1 thread and 1 rank x 1 thread, in turn, REPS times.
# Per case: the stretch's wall time (best and median), its ns per element-step, and for the ranks
# the share of the run spent in their exchanges (waiting included) and the bytes each rank sends per
# step (run.json's `ranks`). Writes bench/mpi.md.
# Usage: [COUNTS="10000 100000"] [REPS=3] bench/mpi.sh [build dir]   (about 10 minutes)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
gsdem=${1:-$root/build}/bin/gsdem
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/widened_flask.sh"
. "$here/dense_stretch.sh"
mpirun=(mpirun --oversubscribe)
[ "$(id -u)" = 0 ] && mpirun+=(--allow-run-as-root)
quiet=(--quiet --set output.particles=false --set output.walls=false --set output.checkpoint_every_s=0)
: > "$work/rows"
for n in ${COUNTS:-10000 100000}; do
  echo "$n elements: the fill"
  dense_stretch "$gsdem" "$n" "$work"
  for rep in $(seq "${REPS:-3}"); do
    for case in 1x2 2x1 1x1; do
      ranks=${case%x*} threads=${case#*x}
      out="$work/$case"
      if [ "$ranks" = 1 ]; then
        OMP_NUM_THREADS=$threads "$gsdem" run "$work/stretch.yaml" -o "$out" --threads "$threads" --overwrite \
          "${quiet[@]}" "${widened[@]}" > /dev/null
      else
        OMP_NUM_THREADS=$threads "${mpirun[@]}" -np "$ranks" "$gsdem" run "$work/stretch.yaml" -o "$out" \
          --threads "$threads" --overwrite "${quiet[@]}" "${widened[@]}" > /dev/null 2>&1
      fi
      python3 - "$n" "$case" "$out" >> "$work/rows" <<'PY'
import json, sys
n, case, d = sys.argv[1:]
run = json.load(open(d + "/run.json"))
p = run["phases"][0]
r = run.get("ranks", {})
share = max(r.get("communication_share", [0]))
sent = max(r.get("bytes_sent_per_step", [0]))
print(n, case, p["steps"], p["wall_s"], share, sent, max(r.get("ghosts", [0])))
PY
      tail -n 1 "$work/rows"
    done
  done
done
commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
python3 - "$work/rows" "$here/mpi.md" "$commit" "$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)" \
  "$(nproc)" "${REPS:-3}" "$(mpirun --version | head -n 1)" <<'PY'
import datetime, statistics, sys
rows_path, md, commit, cpu, cores, reps, mpi = sys.argv[1:]
rows = [l.split() for l in open(rows_path)]
cases = {}
for n, case, steps, wall, share, sent, ghosts in rows:
    cases.setdefault((int(n), case), []).append((float(wall), int(steps), float(share), float(sent), int(ghosts)))
L = ["# Ranks against threads: the dense squeeze on one machine", "",
     f"- date {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC, commit {commit}, {cpu}, {cores} cores, {mpi}",
     f"- command: `bench/mpi.sh` (REPS={reps}): examples/squeeze-650.yaml widened to N elements, filled to rest",
     "  once, then 0.02 s of its squeeze (plate at 0.2 m/s) from that packing in each case, the cases in turn;",
     "  wall time of the squeeze phase (run.json), best and median of the repetitions",
     "- ranks: `mpirun --oversubscribe -np R gsdem run ... --threads T`; exchanges: the largest rank's share of",
     "  the run's wall time spent in MPI's calls (waiting for the other rank included) and bytes sent per step",
     "",
     "| elements | ranks x threads | steps | best s | median s | ns per element-step | best over 1 x 2's | exchanges share | bytes per step per rank | ghosts per rank |",
     "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
for (n, case), runs in sorted(cases.items(), key=lambda kv: (kv[0][0], ["1x2", "2x1", "1x1"].index(kv[0][1]))):
    walls = [w for w, *_ in runs]
    best, median = min(walls), statistics.median(walls)
    steps, share, sent, ghosts = runs[0][1], max(r[2] for r in runs), max(r[3] for r in runs), runs[0][4]
    threaded = min(w for w, *_ in cases[(n, "1x2")])
    ranks, threads = case.split("x")
    speed = threaded / best  # above 1: faster than one rank on two threads
    L.append(f"| {n} | {ranks} x {threads} | {steps} | {best:.2f} | {median:.2f} | {1e9 * best / (n * steps):.1f} | "
             f"{speed:.2f} | {'%.1f %%' % (100 * share) if ranks != '1' else '-'} | "
             f"{'%.0f' % sent if ranks != '1' else '-'} | {ghosts if ranks != '1' else '-'} |")
L += ["", "\"best over 1 x 2's\": the threaded run's best time over this case's; 2 ranks x 1 thread against 1 rank",
      "x 2 threads is what a rank's column costs against a thread's slab on the same two cores."]
open(md, "w").write("\n".join(L) + "\n")
print("\n".join(L))
PY
