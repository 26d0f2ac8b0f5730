<?xml version="1.0" ?>
<!-- GUI note preview test: Wavelet, New Ray in the Sonification dock, a click on the piano
     legend, then a 1.5 s QtTesting "pause" (OpenAL plays on its own thread meanwhile) while the 0.6 s
     note plays through the AudioPlayer proxy's PlayNotes on OpenAL's wave-file backend
     (ALSOFT_CONF set by ctest); check_previewed_note.py analyses the file. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/NewRay" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/LegendSection/PianoKeyboard" command="mousePress" arguments="1,1,0,60,20" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/LegendSection/PianoKeyboard" command="mouseRelease" arguments="1,0,0,60,20" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="1500" />
</pqevents>
