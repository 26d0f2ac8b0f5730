<?xml version="1.0" ?>
<!-- GUI test (OpenAL's wave-file backend as the device): the key heard is lit only while it
     sounds. Wavelet, New Ray, a 60 s scan (29 modes, about 2 s each): Next mode plays the
     first mode, D4 (key 62, as the status line says), which is lit on the piano at once; once
     the mode has been heard (3.5 s of free running) no key is lit. Play, half a second, Stop:
     no key is lit either. The old transport never cleared its sounding key, so the last key
     heard stayed lit. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/NewRay" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TransportSection/Transport/ScanDuration" command="set_string" arguments="60" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/LegendSection/PianoKeyboard" property="soundingKey" arguments="-1" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TransportSection/Transport/NextMode" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/LegendSection/PianoKeyboard" property="soundingKey" arguments="62" />
  <pqevent object="pqClientMainWindow" command="process_events" arguments="3500" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/LegendSection/PianoKeyboard" property="soundingKey" arguments="-1" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TransportSection/Transport/Play" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow" command="process_events" arguments="500" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TransportSection/Transport/Stop" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/LegendSection/PianoKeyboard" property="soundingKey" arguments="-1" />
</pqevents>
