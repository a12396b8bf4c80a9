#!/usr/bin/env bash
# SIGTERM to mpirun (what a batch system's end of allocation or Ctrl-C sends) stops every rank of a
# run at one step: the job ends within seconds, run.json says "stopped" at the step, and history.csv
# has no half-written line. A rank killed outright (kill -9) ends the job within 30 s, no rank left
# waiting for it.
# Usage: stop_ranks.sh MPIRUN_COMMAND... -- GSDEM SCENE WORK_DIR
set -euo pipefail
. "$(dirname "$0")/mpirun_args.sh"
gsdem=$1 scene=$2 work=$3
rm -rf "$work" "$work.killed"
OMP_NUM_THREADS=1 "${mpirun[@]}" -np 2 "$gsdem" run "$scene" -o "$work" -q --threads 1 &
job=$!
# Well into the run in DIR: a few hundred history rows.
wait_for_rows() {
  for _ in $(seq 600); do
    [ -f "$1/history.csv" ] && [ "$(wc -l <"$1/history.csv")" -gt 300 ] && return
    sleep 0.1
  done
}
wait_for_rows "$work"
kill -TERM "$job"
start=$SECONDS
rc=0
wait "$job" || rc=$?
took=$((SECONDS - start))
status=$(python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print(j['status'], j['steps'])" "$work/run.json")
echo "stop_ranks: mpirun exit $rc after ${took} s; run.json: $status"
[ "$took" -le 30 ] || { echo "stop_ranks: the ranks took ${took} s to stop"; exit 1; }
case "$status" in stopped*) ;; *) echo "stop_ranks: run.json says '$status', not stopped"; exit 1 ;; esac
# Every line of history.csv whole: as many fields as its header.
python3 - "$work/history.csv" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
bad = [k for k, r in enumerate(rows) if len(r) != len(rows[0])]
if bad: sys.exit("history.csv: line %d is not whole" % (bad[0] + 1))
print("history.csv: %d whole rows" % (len(rows) - 1))
PY

# kill -9 of one rank: Open MPI ends the job.
OMP_NUM_THREADS=1 "${mpirun[@]}" -np 2 "$gsdem" run "$scene" -o "$work.killed" -q --threads 1 --overwrite &
job=$!
wait_for_rows "$work.killed"
rank=$(pgrep -P "$job" -f "gsdem run" | tail -n 1)
kill -KILL "$rank"
start=$SECONDS
rc=0
wait "$job" || rc=$?
took=$((SECONDS - start))
left=$(pgrep -f -- "-o $work.killed" || true)
echo "stop_ranks: rank pid $rank killed; mpirun exit $rc after ${took} s; ranks left: ${left:-none}"
[ "$rc" -ne 0 ] && [ "$took" -le 30 ] && [ -z "$left" ] || { echo "stop_ranks: the job did not end"; exit 1; }
