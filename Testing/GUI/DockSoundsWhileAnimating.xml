<?xml version="1.0" ?>
<!-- GUI test of background mode ("Sound while animating"): open Data/alarm_series.pvd, New
     Ray (the data's diagonal) with a 0.5 s scan, then Temporal Sonification on the series (its
     one alarm: t = 30). With "Sound while animating" on, Next Frame to t = 20 (no alarm) must
     play the ray's audio at t = 20; Next Frame to t = 30 must play the alarm cue, then the
     ray's audio at t = 30. OpenAL writes what is played to a wave file (ALSOFT_CONF set by
     ctest), which check_sounded_alarm.py checks. The Current Time toolbar is checked by its
     step index (2: t = 30), the one widget of it that ParaView 5.11 and 5.13 share (5.13
     replaced the time line edit, timeValue, by a combo box). -->
<pqevents>
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/alarm_series.pvd" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/NewRay" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TransportSection/Transport/ScanDuration" command="set_string" arguments="0.5" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mousePress" arguments="1,1,0,60,8,/0:0/0:0" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mouseRelease" arguments="1,0,0,60,8,/0:0/0:0" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Sonification" command="activate" arguments="TemporalSonification" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TimeSection/TimeAlarm/AlarmList" property="modelRowCount" arguments="1" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TimeSection/TimeAlarm/SoundWhileAnimating" command="set_boolean" arguments="true" />
  <pqevent object="pqClientMainWindow/VCRToolbar/actionVCRNextFrame" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="1500" />
  <pqevent object="pqClientMainWindow/VCRToolbar/actionVCRNextFrame" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="2500" />
  <pqcheck object="pqClientMainWindow/currentTimeToolbar/AnimationTimeWidget/timestepValue" property="value" arguments="2" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TimeSection/TimeStatus" property="text" arguments="Alarm at t = 30" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TimeSection/TimeAlarm/SoundWhileAnimating" command="set_boolean" arguments="false" />
</pqevents>
