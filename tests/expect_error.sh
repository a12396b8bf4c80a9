#!/usr/bin/env bash
# A command that must fail: expect_error.sh CODE MESSAGE COMMAND [ARGS...] passes when COMMAND exits
# with CODE and its stderr holds MESSAGE (a fixed string), so a failure test cannot pass on a crash
# or on an error that says something else.
set -u
want_rc=$1 want_msg=$2
shift 2
msg=$("$@" 2>&1 >/dev/null); rc=$?
if [ "$rc" -ne "$want_rc" ]; then echo "$*: exit $rc, expected $want_rc: $msg"; exit 1; fi
case "$msg" in
  *"$want_msg"*) echo "$*: exit $rc: $msg" ;;
  *) echo "$*: the message does not say '$want_msg': $msg"; exit 1 ;;
esac
