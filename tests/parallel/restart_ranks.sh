#!/usr/bin/env bash
# A run on 2 ranks stopped and continued with --restart on 2 ranks ends with the outputs of the run
# that never stopped, byte for byte (history.csv, every snapshot's pieces and index, both .pvd):
#  - stopped by SIGTERM to its ranks (every rank writes its checkpoint at one step; to the ranks
#    themselves, as mpirun forwards a signal only after a while, by when the short run may have
#    finished: stop_ranks.sh covers the signal through mpirun);
#  - one rank killed (kill -9): continued from the ranks' last periodic checkpoints.
# (Continued on another rank count: restart_other_ranks.py.)
# Usage: restart_ranks.sh MPIRUN_COMMAND... -- GSDEM SCENE WORK_DIR
set -u
. "$(dirname "$0")/mpirun_args.sh"
gsdem=$1 scene=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
opts=(-q --threads 1 --set output.checkpoint_every_s=0.05 --set phases.1.speed_m_per_s=0.05)
export OMP_NUM_THREADS=1
"${mpirun[@]}" -np 2 "$gsdem" run "$scene" -o "$work/ref" "${opts[@]}" > /dev/null 2>&1 || fail "the uninterrupted run failed"

same_as_ref() {  # DIR WHAT
  local d=$1 what=$2
  cmp "$work/ref/history.csv" "$d/history.csv" || fail "$what: history.csv differs"
  for series in particles walls; do
    cmp "$work/ref/$series.pvd" "$d/$series.pvd" || fail "$what: $series.pvd differs"
    diff <(ls "$work/ref/$series") <(ls "$d/$series") > /dev/null || fail "$what: other $series files"
    for f in "$work/ref/$series"/*; do cmp -s "$f" "$d/$series/${f##*/}" || fail "$what: $series/${f##*/} differs"; done
  done
  python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['status'] == 'finished', j['status']" \
    "$d/run.json" || fail "$what: not finished"
  echo "$what: continued, the same files as the uninterrupted run ($(ls "$d/particles" | wc -l) snapshot files)"
}

# Started, and stopped or killed once history.csv has ROWS rows.
start_and() {  # DIR ROWS ACTION
  local d=$1 rows=$2 action=$3
  "${mpirun[@]}" -np 2 "$gsdem" run "$scene" -o "$d" "${opts[@]}" > /dev/null 2>&1 &
  local job=$!
  for _ in $(seq 600); do
    [ -f "$d/history.csv" ] && [ "$(wc -l < "$d/history.csv")" -gt "$rows" ] && break
    sleep 0.05
  done
  local ranks
  ranks=$(pgrep -P "$job" -f "gsdem run")
  # shellcheck disable=SC2086  # one pid a word
  if [ "$action" = term ]; then kill -TERM $ranks; else kill -KILL "$(echo "$ranks" | tail -n 1)"; fi
  wait "$job"
}

start_and "$work/stopped" 200 term
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['status'] == 'stopped', j['status']" \
  "$work/stopped/run.json" || fail "SIGTERM: run.json does not say stopped"
"${mpirun[@]}" -np 2 "$gsdem" run "$scene" --restart "$work/stopped" "${opts[@]}" > /dev/null 2>&1 || fail "the restart failed"
same_as_ref "$work/stopped" "stopped by SIGTERM"

start_and "$work/killed" 250 kill
ls "$work/killed/checkpoints/rank_0_of_2" "$work/killed/checkpoints/rank_1_of_2" > /dev/null || fail "no rank checkpoints"
"${mpirun[@]}" -np 2 "$gsdem" run "$scene" --restart "$work/killed" "${opts[@]}" > /dev/null 2>&1 || fail "the restart failed"
same_as_ref "$work/killed" "one rank killed"
echo "restart_ranks: passed"
