<?xml version="1.0" ?>
<!-- GUI playback test: Wavelet, New Ray in the Sonification dock, scan duration 0.5 s, Play,
     then a 2 s QtTesting "pause" (OpenAL plays on its own thread meanwhile), then
     Stop. OpenAL runs on its wave-file backend (ALSOFT_CONF set by ctest), so
     what was played lands in a file that check_played_wave.py compares with the ray audio. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/NewRay" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TransportSection/Transport/ScanDuration" command="set_string" arguments="0.5" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TransportSection/Transport/Play" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="2000" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TransportSection/Transport/Stop" command="activate" arguments="" />
</pqevents>
