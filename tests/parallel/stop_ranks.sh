#!/usr/bin/env bash
# SIGTERM to mpirun (what a batch system's end of allocation or Ctrl-C sends) stops every rank of a
# run at one step: the job ends within seconds, run.json says "stopped" at the step, and history.csv
# has no half-written line.
# Usage: stop_ranks.sh MPIRUN_COMMAND... -- GSDEM SCENE WORK_DIR
set -euo pipefail
mpirun=()
while [ "$1" != "--" ]; do mpirun+=("$1"); shift; done
shift
gsdem=$1 scene=$2 work=$3
rm -rf "$work"
OMP_NUM_THREADS=1 "${mpirun[@]}" -np 2 "$gsdem" run "$scene" -o "$work" -q --threads 1 &
job=$!
# Well into the run: a few hundred history rows.
for _ in $(seq 600); do
  [ -f "$work/history.csv" ] && [ "$(wc -l <"$work/history.csv")" -gt 300 ] && break
  sleep 0.1
done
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
