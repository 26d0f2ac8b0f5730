<?xml version="1.0" ?>
<!-- GUI test: the piano legend shows the view's note colours from the start. Wavelet, New Ray:
     before any Play, every key of the dock's piano must have the colour that the MIDIKey
     lookup table of the view's note legend gives its key (pianoMatchesLegend compares them,
     within one 8-bit step). The old dock read the table before the legend was set and showed
     ParaView's default blue-white-red until a Play refreshed it. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/NewRay" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock" property="pianoMatchesLegend" arguments="agree" />
</pqevents>
