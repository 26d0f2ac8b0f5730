#!/usr/bin/env bash
# Makes Data/dock_panel.png, the README's picture of the Sonification dock: ParaView at
# 1280x1024 (the whole Xvfb screen, as maximized) with a ray snapped along x through the
# Wavelet, the dock with every section expanded, shown twice side by side: at the top, and
# scrolled to the end (the dock scrolls vertically, so one screen does not hold it all).
# Usage: bash Data/make_dock_panel.sh BUILD_DIR  (needs Xvfb and ffmpeg)
set -eu
build=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$tmp"' EXIT
# Settings of a fresh user (read without --dr): no welcome dialog, a 1280x1024 main window.
mkdir -p "$tmp/home/config/ParaView"
# ParaView names its settings file after its full version (ParaView5.11.0.ini, ParaView5.13.2.ini).
pv_version=$(pvpython --version 2>/dev/null | grep -o '[0-9][0-9.]*' | head -n 1)
printf '[General]\nGeneralSettings.ShowWelcomeDialog=0\n[MainWindow]\nSize=@Size(1280 1024)\n' > "$tmp/home/config/ParaView/ParaView$pv_version.ini"
printf '{"settings":{"GeneralSettings":{"ShowWelcomeDialog":0}}}\n' \
  > "$tmp/home/config/ParaView/ParaView-UserSettings.json"
mkfifo "$tmp/displayfd"
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$tmp/displayfd" >/dev/null 2>&1 &
read -r display <"$tmp/displayfd"
body="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body"
scrollbar="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_vcontainer/1QScrollBar0"
shot() { # $1 = name, $2 = extra events
  cat > "$tmp/$1.xml" <<XML
<?xml version="1.0" ?>
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="$body/RaysSection/NewRay" command="activate" arguments="" />
  <pqevent object="$body/RaysSection/SnapX" command="activate" arguments="" />
  $2
</pqevents>
XML
  rm -rf "$tmp/home/.cache"
  HOME=$tmp/home XDG_CONFIG_HOME=$tmp/home/config DISPLAY=:$display paraview \
    "--plugin-search-paths=$build/SonicVolume" --plugins=SonicVolume \
    "--test-script=$tmp/$1.xml" >"$tmp/$1.log" 2>&1 &
  local pid=$!
  # The script is done when the client says so; then let it paint.
  local waited=0
  until grep -q 'is finished' "$tmp/$1.log"; do
    sleep 1; waited=$((waited + 1))
    if [ "$waited" -gt 180 ]; then echo "the client did not finish $1.xml" >&2; exit 1; fi
  done
  sleep 2
  ffmpeg -loglevel error -y -f x11grab -video_size 1280x1024 -i ":$display" -frames:v 1 "$tmp/$1.png"
  kill "$pid"; wait "$pid" 2>/dev/null || true
}
shot top ""
shot end "<pqevent object=\"$scrollbar\" command=\"set_int\" arguments=\"100000\" />"
# The dock: from its left edge (x 960 at this window size) to the screen's right edge, below
# the toolbars down to the status bar.
ffmpeg -loglevel error -y -i "$tmp/top.png" -i "$tmp/end.png" -filter_complex \
  "[0]crop=320:850:960:145,pad=332:850:0:0:white[top];[1]crop=320:850:960:145[end];[top][end]hstack" \
  -frames:v 1 "$here/dock_panel.png"
echo "wrote $here/dock_panel.png"
