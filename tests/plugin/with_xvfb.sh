#!/bin/sh
# with_xvfb.sh FIRST_DISPLAY COMMAND...: runs COMMAND under an Xvfb server of its own, on the
# first free display from FIRST_DISPLAY. Used instead of `xvfb-run -a`, whose Xvfb resets when
# its last client leaves: ParaView closes a first X connection just before opening its render
# window, and about one run in ten then failed with "bad X server connection". Here Xvfb runs
# with -noreset, and the command starts only once the server's socket is there.
first=$1
shift
n=$first
for attempt in 1 2 3 4 5; do
  while [ -e "/tmp/.X$n-lock" ] || [ -e "/tmp/.X11-unix/X$n" ]; do n=$((n + 1)); done
  log=$(mktemp)
  # -noreset: by default Xvfb resets when its last client leaves, and ParaView opens and closes
  # a first connection (capabilities) just before the render window's: that one could then
  # hit the reset ("bad X server connection").
  Xvfb ":$n" -screen 0 1280x1024x24 -nolisten tcp -noreset >"$log" 2>&1 &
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
