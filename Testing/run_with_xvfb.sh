#!/usr/bin/env bash
# Usage: run_with_xvfb.sh XVFB COMMAND [ARGS...]
#
# Runs COMMAND on its own Xvfb server (1280x1024, 24-bit) and exits with COMMAND's status.
# Every test that needs an X server goes through this script (ctest -j runs several at once,
# and other build trees on the machine may run theirs too).
#
# The display: `Xvfb -displayfd` chooses a free display number itself (it creates the
# display's lock file exclusively and listens before it answers) and writes it to the given
# descriptor, so two servers can never be handed the same display. `xvfb-run -a` instead
# probes for a free number first and starts the server after, which races: two tests could
# pick the same number, and one then fails with "bad X server connection" (the old flake of
# Python.VortexDemoState). The server is killed when COMMAND ends, fails, or this script is
# interrupted or terminated (ctest's timeout); its log is printed when COMMAND fails.
#
# COMMAND also gets a fresh, throw-away HOME, XDG_CONFIG_HOME and XDG_RUNTIME_DIR, so neither
# a user's ParaView settings nor state left by an earlier run can change what a test sees.
# PV_PLUGIN_PATH is cleared so that only the plugins named on the command line are loaded.
set -u
xvfb=$1
shift

tmp=$(mktemp -d "${TMPDIR:-/tmp}/sonicvolume-xvfb.XXXXXX") || exit 1
xvfb_pid=
cmd_pid=
cleanup() {
  if [ -n "$cmd_pid" ]; then
    kill -TERM "$cmd_pid" 2>/dev/null
    wait "$cmd_pid" 2>/dev/null
  fi
  if [ -n "$xvfb_pid" ]; then
    kill -TERM "$xvfb_pid" 2>/dev/null
    wait "$xvfb_pid" 2>/dev/null
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 143' TERM
trap 'exit 130' INT
trap 'exit 129' HUP

mkdir -p "$tmp/config" "$tmp/data" "$tmp/cache" "$tmp/runtime"
chmod 700 "$tmp/runtime"

# The display number arrives through a pipe on descriptor 3: read blocks until Xvfb has
# written it (it is then listening) or has exited (end of file).
mkfifo "$tmp/displayfd" || exit 1
"$xvfb" -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp -noreset \
  3>"$tmp/displayfd" >"$tmp/xvfb.log" 2>&1 &
xvfb_pid=$!
display=
if ! read -r -t 60 display <"$tmp/displayfd" || [ -z "$display" ]; then
  echo "run_with_xvfb.sh: Xvfb did not report a display within 60 s" >&2
  echo "--- Xvfb log ---" >&2
  cat "$tmp/xvfb.log" >&2
  exit 1
fi

DISPLAY=":$display"
HOME=$tmp
XDG_CONFIG_HOME=$tmp/config
XDG_DATA_HOME=$tmp/data
XDG_CACHE_HOME=$tmp/cache
XDG_RUNTIME_DIR=$tmp/runtime
export DISPLAY HOME XDG_CONFIG_HOME XDG_DATA_HOME XDG_CACHE_HOME XDG_RUNTIME_DIR
unset PV_PLUGIN_PATH PV_PLUGIN_CONFIG_FILE XAUTHORITY

"$@" &
cmd_pid=$!
wait "$cmd_pid"
status=$?
cmd_pid=
if [ "$status" -ne 0 ]; then
  echo "--- run_with_xvfb.sh: exit status $status on DISPLAY=$DISPLAY; Xvfb log ---"
  cat "$tmp/xvfb.log"
fi
exit "$status"
