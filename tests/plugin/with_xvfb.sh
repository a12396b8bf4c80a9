#!/bin/sh
# with_xvfb.sh FIRST_DISPLAY COMMAND...: runs COMMAND under an Xvfb server of its own.
# Used instead of `xvfb-run -a`, which under a parallel ctest sometimes handed pvpython a
# display that refused the connection ("bad X server connection"): here the server is known
# to be up (its socket exists and it stays alive) before the command starts, and a display
# that fails is replaced by the next free one.
first=$1
shift
n=$first
for attempt in 1 2 3 4 5; do
  while [ -e "/tmp/.X$n-lock" ] || [ -e "/tmp/.X11-unix/X$n" ]; do n=$((n + 1)); done
  log=$(mktemp)
  Xvfb ":$n" -screen 0 1280x1024x24 -nolisten tcp >"$log" 2>&1 &
  pid=$!
  i=0
  while [ $i -lt 100 ] && [ ! -S "/tmp/.X11-unix/X$n" ] && kill -0 $pid 2>/dev/null; do
    sleep 0.1
    i=$((i + 1))
  done
  if [ -S "/tmp/.X11-unix/X$n" ] && kill -0 $pid 2>/dev/null; then
    DISPLAY=":$n" "$@"
    rc=$?
    if [ $rc -ne 0 ]; then
      # Show why the X server may have gone away.
      echo "with_xvfb.sh: exit $rc on :$n; Xvfb alive: $(kill -0 $pid 2>/dev/null && echo yes || echo no)" >&2
      cat "$log" >&2
    fi
    kill $pid 2>/dev/null
    wait $pid 2>/dev/null
    rm -f "$log"
    exit $rc
  fi
  kill $pid 2>/dev/null
  wait $pid 2>/dev/null
  rm -f "$log"
  n=$((n + 1))
done
echo "with_xvfb.sh: no Xvfb server could be started" >&2
exit 1
