#!/usr/bin/env bash
# A checkpoint of another run of the same scene, copied into a run's checkpoints as its newest (the
# same scene on one thread and on two: other round-off, so other history rows): --restart says so
# naming the file, and continues from the run's own checkpoint, ending bit for bit as the run that
# never stopped. The run continued is the one of fewer steps, so that the other's newest checkpoint
# is newer than its own.
# Usage: foreign_checkpoint.sh GSDEM SCENE WORK_DIR
set -u
gsdem=$1 scene=$2 work=$3
opts=(--quiet --set output.checkpoint_every_s=0.05)
fail() { echo "foreign_checkpoint: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
"$gsdem" run "$scene" -o "$work/one" --threads 1 "${opts[@]}" || fail "the run on one thread failed"
"$gsdem" run "$scene" -o "$work/two" --threads 2 "${opts[@]}" || fail "the run on two threads failed"
newest() { ls "$1/checkpoints"/checkpoint_*.gsdc | sort | tail -1; }
if [[ "$(basename "$(newest "$work/one")")" > "$(basename "$(newest "$work/two")")" ]]; then
  whole=$work/two threads=2 other=$work/one
else
  whole=$work/one threads=1 other=$work/two
fi
# The run to continue: the whole run without its newest checkpoint, the other run's newest in its place.
cp -r "$whole" "$work/run"
own=$(newest "$work/run")
rm "$own"
foreign=$(newest "$other")
cp "$foreign" "$work/run/checkpoints/"
copied="$work/run/checkpoints/$(basename "$foreign")"
[ "$(newest "$work/run")" = "$copied" ] || fail "the copied checkpoint is not the newest"
"$gsdem" run "$scene" --restart "$work/run" --threads "$threads" "${opts[@]}" 2> "$work/restart.err" || {
  cat "$work/restart.err"; fail "the restart failed"; }
grep -q "warning: checkpoint $copied is not of this run's outputs: .*; an older one is used" "$work/restart.err" ||
  { cat "$work/restart.err"; fail "the restart did not name the other run's checkpoint"; }
cmp "$whole/history.csv" "$work/run/history.csv" || fail "history.csv differs from the run that never stopped"
cmp "$whole/particles.pvd" "$work/run/particles.pvd" || fail "particles.pvd differs"
last=$(ls "$whole/particles" | sort | tail -1)
cmp "$whole/particles/$last" "$work/run/particles/$last" || fail "the last snapshot differs"
echo "foreign_checkpoint: $(basename "$copied") of the other run named and passed over; continued from the run's own, the same files as the run that never stopped (on $threads thread(s))"
