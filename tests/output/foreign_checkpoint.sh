#!/usr/bin/env bash
# A checkpoint of another run of the same scene, copied into a run's checkpoints as its newest (the
# other run on two threads: the same scene, other round-off, so other history rows): --restart says
# so naming the file, and continues from the run's own checkpoint, ending bit for bit as the run
# that never stopped.
# Usage: foreign_checkpoint.sh GSDEM SCENE WORK_DIR
set -u
gsdem=$1 scene=$2 work=$3
opts=(--quiet --set output.checkpoint_every_s=0.05)
fail() { echo "foreign_checkpoint: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
"$gsdem" run "$scene" -o "$work/whole" --threads 1 "${opts[@]}" || fail "the run failed"
"$gsdem" run "$scene" -o "$work/other" --threads 2 "${opts[@]}" || fail "the other run failed"
# The run to continue: the whole run without its newest checkpoint, the other run's newest in its place.
cp -r "$work/whole" "$work/run"
own=$(ls "$work/run/checkpoints"/checkpoint_*.gsdc | sort | tail -1)
rm "$own"
foreign=$(ls "$work/other/checkpoints"/checkpoint_*.gsdc | sort | tail -1)
cp "$foreign" "$work/run/checkpoints/"
copied="$work/run/checkpoints/$(basename "$foreign")"
[ "$(ls "$work/run/checkpoints"/checkpoint_*.gsdc | sort | tail -1)" = "$copied" ] || fail "the copied checkpoint is not the newest"
"$gsdem" run "$scene" --restart "$work/run" --threads 1 "${opts[@]}" 2> "$work/restart.err" || {
  cat "$work/restart.err"; fail "the restart failed"; }
grep -q "warning: checkpoint $copied is not of this run's outputs: .*; an older one is used" "$work/restart.err" ||
  { cat "$work/restart.err"; fail "the restart did not name the other run's checkpoint"; }
cmp "$work/whole/history.csv" "$work/run/history.csv" || fail "history.csv differs from the run that never stopped"
cmp "$work/whole/particles.pvd" "$work/run/particles.pvd" || fail "particles.pvd differs"
last=$(ls "$work/whole/particles" | sort | tail -1)
cmp "$work/whole/particles/$last" "$work/run/particles/$last" || fail "the last snapshot differs"
echo "foreign_checkpoint: $(basename "$copied") of the other run named and passed over; continued from the run's own, the same files as the run that never stopped"
