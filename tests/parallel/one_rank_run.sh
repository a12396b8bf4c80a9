#!/usr/bin/env bash
# gsdem started by mpirun on one rank is the program started by hand: the same scene run both ways
# leaves the same history.csv and particles, byte for byte (MPI initialised changes nothing).
# Usage: one_rank_run.sh MPIRUN_COMMAND... -- GSDEM SCENE WORK_DIR
set -euo pipefail
. "$(dirname "$0")/mpirun_args.sh"
gsdem=$1 scene=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
short=(--set phases.0.max_time_s=0.05 --set phases.1.max_time_s=0.02 --set phases.2.max_time_s=0.005 --threads 1 -q)
OMP_NUM_THREADS=1 "$gsdem" run "$scene" -o "$work/alone" "${short[@]}"
OMP_NUM_THREADS=1 "${mpirun[@]}" -np 1 "$gsdem" run "$scene" -o "$work/mpirun" "${short[@]}"
cmp "$work/alone/history.csv" "$work/mpirun/history.csv"
last=$(ls "$work/alone/particles" | tail -n 1)
cmp "$work/alone/particles/$last" "$work/mpirun/particles/$last"
echo "one_rank_run: history.csv ($(wc -l <"$work/alone/history.csv") lines) and $last the same with and without mpirun"
