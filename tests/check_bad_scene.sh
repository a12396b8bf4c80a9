#!/usr/bin/env bash
# A malformed scene must give exit code 2 (the README's promise for bad input) and a message naming
# the key (the fixture's "# expect:" line), for both `gsdem check` and `gsdem run`, and `run` must
# write nothing.
set -u
gsdem=$1 scene=$2
expect=$(sed -n 's/^# expect: //p' "$scene" | head -n 1)
[ -n "$expect" ] || { echo "fixture $scene has no '# expect:' line"; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for cmd in check run; do
  if [ "$cmd" = run ]; then args=(run "$scene" -o "$out/run" --quiet); else args=(check "$scene"); fi
  msg=$("$gsdem" "${args[@]}" 2>&1 >/dev/null); rc=$?
  if [ $rc -ne 2 ]; then echo "gsdem $cmd $scene: exit $rc, expected 2 (bad input): $msg"; exit 1; fi
  case "$msg" in
    *"$expect"*) echo "gsdem $cmd: exit $rc: $msg" ;;
    *) echo "gsdem $cmd $scene: message does not name '$expect': $msg"; exit 1 ;;
  esac
done
if [ -e "$out/run" ]; then echo "gsdem run wrote $out/run for a bad scene"; exit 1; fi
exit 0
