#!/usr/bin/env bash
# Runs that are stopped and continued end with the outputs of the run that never stopped, bit for
# bit: history.csv, every snapshot and both .pvd files, run.json's final state and step count.
#  - killed (SIGKILL) at random moments, KILLS times, each time continued with --restart (or
#    started again when the kill came before the first checkpoint);
#  - stopped by SIGTERM: exit 143, run.json "stopped", then continued;
#  - the newest checkpoint of the finished run damaged: a restart names it, continues from the
#    one before and rewrites the same tail;
#  - another scene (--set seed=2) refused, naming the checkpoint.
# Usage: kill_restart.sh GSDEM SCENE [KILLS] [SEED]
set -u
gsdem=$1 scene=$2 kills=${3:-5}
RANDOM=${4:-$$}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
opts=(--threads 2 --quiet --set output.checkpoint_every_s=0.02)

start=$(date +%s.%N)
"$gsdem" run "$scene" -o "$work/ref" "${opts[@]}" > /dev/null || fail "the uninterrupted run failed"
wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.3f", b - a }')
echo "uninterrupted: ${wall} s, its start included"

same_as_ref() {  # DIR WHAT: DIR's outputs are the uninterrupted run's
  local d=$1 what=$2
  cmp "$work/ref/history.csv" "$d/history.csv" || fail "$what: history.csv differs"
  for series in particles walls; do
    cmp "$work/ref/$series.pvd" "$d/$series.pvd" || fail "$what: $series.pvd differs"
    diff <(ls "$work/ref/$series") <(ls "$d/$series") > /dev/null || fail "$what: other $series snapshots"
    for f in "$work/ref/$series"/*; do
      cmp -s "$f" "$d/$series/${f##*/}" || fail "$what: $series/${f##*/} differs"
    done
  done
  python3 - "$work/ref/run.json" "$d/run.json" "$what" <<'PY' || exit 1
import json, sys
ref, run = (json.load(open(p)) for p in sys.argv[1:3])
assert run["status"] == "finished", (sys.argv[3], run["status"])
for key in ("final", "steps", "simulated_time_s", "phases", "target_pressure_reached", "void_fraction_after_fill"):
    a, b = ref[key], run[key]
    if key == "phases":  # wall-clock times differ
        a = [{k: v for k, v in p.items() if "wall" not in k and "per_s" not in k} for p in a]
        b = [{k: v for k, v in p.items() if "wall" not in k and "per_s" not in k} for p in b]
    assert a == b, "%s: run.json %s differs: %s vs %s" % (sys.argv[3], key, a, b)
PY
}

has_checkpoint() { compgen -G "$1/checkpoints/checkpoint_*.gsdc" > /dev/null; }

# Killed at random moments.
d=$work/killed
restarts=0 at=""
for ((k = 0; k < kills; ++k)); do
  if has_checkpoint "$d"; then
    cmd=(run "$scene" --restart "$d"); restarts=$((restarts + 1))
  else
    cmd=(run "$scene" -o "$d" --overwrite)
  fi
  "$gsdem" "${cmd[@]}" "${opts[@]}" > /dev/null 2>> "$work/killed.err" &
  pid=$!
  sleep "$(awk -v w="$wall" -v r=$RANDOM 'BEGIN { printf "%.3f", (0.1 + 0.8 * r / 32767) * w }')"
  kill -KILL $pid 2> /dev/null
  { wait $pid; } 2> /dev/null  # without the shell's "Killed"
  rc=$?
  [ $rc -eq 0 ] && break  # finished before the kill
  [ $rc -eq 137 ] || fail "a run to be killed exited $rc: $(tail -3 "$work/killed.err")"
  at="$at $(python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); print("%.3g" % j["simulated_time_s"])' \
    "$d/run.json" 2> /dev/null || echo "?")"
done
if [ $rc -ne 0 ]; then
  has_checkpoint "$d" || fail "no checkpoint after $kills kills"
  "$gsdem" run "$scene" --restart "$d" "${opts[@]}" > /dev/null 2>> "$work/killed.err" || fail "the last restart failed"
  restarts=$((restarts + 1))
fi
same_as_ref "$d" "killed $k times"
echo "killed $k times (the killed runs began at${at} s simulated; ?: killed before they began), $restarts restarts: the outputs bit for bit"

# Stopped by SIGTERM.
d=$work/stopped
"$gsdem" run "$scene" -o "$d" "${opts[@]}" > /dev/null 2> "$work/stopped.err" &
pid=$!
for ((k = 0; k < 600; ++k)); do [ -e "$d/run.json" ] && break; sleep 0.05; done  # the run has started
sleep "$(awk -v w="$wall" -v r=$RANDOM 'BEGIN { printf "%.3f", 0.4 * r / 32767 * w }')"
kill -TERM $pid
wait $pid
rc=$?
if [ $rc -ne 0 ]; then
  [ $rc -eq 143 ] || fail "SIGTERM: exit $rc, expected 143: $(cat "$work/stopped.err")"
  grep -q "stopped by SIGTERM" "$work/stopped.err" || fail "SIGTERM: message: $(cat "$work/stopped.err")"
  python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); assert j["status"] == "stopped", j["status"]' \
    "$d/run.json" || fail "SIGTERM: run.json does not say stopped"
  "$gsdem" run "$scene" --restart "$d" "${opts[@]}" > /dev/null || fail "the restart after SIGTERM failed"
  python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); assert len(j["restarts"]) == 1, j["restarts"]' \
    "$d/run.json" || fail "SIGTERM: run.json does not record the restart"
fi
same_as_ref "$d" "stopped by SIGTERM"
echo "stopped by SIGTERM (exit $rc) and continued: the outputs bit for bit"

# The newest checkpoint damaged: the one before it is taken, the tail run again.
newest=$(ls "$d"/checkpoints/checkpoint_*.gsdc | tail -1)
printf 'X' | dd of="$newest" bs=1 seek=100 conv=notrunc status=none
"$gsdem" run "$scene" --restart "$d" "${opts[@]}" > /dev/null 2> "$work/damaged.err" || fail "restart past a damaged checkpoint"
grep -q "checkpoint $newest is damaged" "$work/damaged.err" || fail "damaged: message: $(cat "$work/damaged.err")"
same_as_ref "$d" "past a damaged checkpoint"
echo "a damaged checkpoint named and passed over: the outputs bit for bit"

# Another scene.
"$gsdem" run "$scene" --restart "$d" "${opts[@]}" --set seed=2 > /dev/null 2> "$work/other.err"
rc=$?
[ $rc -eq 2 ] || fail "another scene: exit $rc, expected 2"
grep -q "checkpoint $d/checkpoints/checkpoint_.*gsdc is of another scene" "$work/other.err" ||
  fail "another scene: message: $(cat "$work/other.err")"
same_as_ref "$d" "after a refused restart"
echo "another scene's restart refused: $(tail -1 "$work/other.err" | cut -c1-120)..."
