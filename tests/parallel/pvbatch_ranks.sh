#!/usr/bin/env bash
# The GreenSand reader and filters under `mpirun pvbatch` give what one process gives of the same
# run (pvbatch_ranks.py says what is compared):
#  - a run on 4 ranks (4 pieces per snapshot) read on 3 ranks (two pieces on the first) and on 5
#    (one rank without a piece);
#  - a run in one process (one file per snapshot) read on 2 ranks (the second without particles).
# Usage: pvbatch_ranks.sh MPIRUN_COMMAND... -- GSDEM PVBATCH PLUGIN SCENE WORK_DIR
set -u
. "$(dirname "$0")/mpirun_args.sh"
gsdem=$1 pvbatch=$2 plugin=$3 scene=$4 work=$5
script="$(dirname "$0")/pvbatch_ranks.py"
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
export OMP_NUM_THREADS=1
"$gsdem" run "$scene" -o "$work/alone" -q --threads 1 > /dev/null || fail "the run in one process failed"
"${mpirun[@]}" -np 4 "$gsdem" run "$scene" -o "$work/ranks" -q --threads 1 > /dev/null || fail "the run on 4 ranks failed"
for run in alone ranks; do
  "$pvbatch" "$script" "$plugin" "$work/$run" "$work/$run.json" || fail "pvbatch alone on the run '$run' failed"
done
for case in "alone 2" "ranks 3" "ranks 5"; do
  set -- $case
  echo "the run '$1' read on $2 ranks:"
  "${mpirun[@]}" -np "$2" "$pvbatch" "$script" "$plugin" "$work/$1" "$work/$1_on_$2.json" "$work/$1.json" ||
    fail "the run '$1' read on $2 ranks is not what one process reads"
done
