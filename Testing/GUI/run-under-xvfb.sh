#!/bin/sh
# Usage: run-under-xvfb.sh XVFB_RUN COMMAND [ARGS...]
#
# Runs COMMAND on a private Xvfb display (1280x1024, 24-bit) with a fresh, throw-away HOME,
# XDG_CONFIG_HOME and XDG_RUNTIME_DIR, so neither a user's ParaView settings nor state left
# by an earlier run can change what the GUI test sees. PV_PLUGIN_PATH is cleared so that
# only the plugins named on the command line are loaded. Exits with COMMAND's status.
xvfb_run=$1
shift

tmp=$(mktemp -d "${TMPDIR:-/tmp}/sonicvolume-gui.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/config" "$tmp/data" "$tmp/cache" "$tmp/runtime"
chmod 700 "$tmp/runtime"

HOME=$tmp
XDG_CONFIG_HOME=$tmp/config
XDG_DATA_HOME=$tmp/data
XDG_CACHE_HOME=$tmp/cache
XDG_RUNTIME_DIR=$tmp/runtime
export HOME XDG_CONFIG_HOME XDG_DATA_HOME XDG_CACHE_HOME XDG_RUNTIME_DIR
unset PV_PLUGIN_PATH PV_PLUGIN_CONFIG_FILE

"$xvfb_run" -a -e "$tmp/xvfb.log" -s "-screen 0 1280x1024x24" "$@"
status=$?
if [ "$status" -ne 0 ] && [ -s "$tmp/xvfb.log" ]; then
  echo "--- Xvfb log ---"
  cat "$tmp/xvfb.log"
fi
exit "$status"
