<?xml version="1.0" ?>
<!-- GUI test of the dock's alarm list: before any Temporal Sonification the Time section says
     why it lists nothing. Open Data/alarm_series.pvd (t = 10, 20, 30, 40; the field changes
     on the ray at t = 30 only, see make_alarm_series.py), add Temporal Sonification from
     Filters > Sonification with its defaults (alarm against the previous step) and Apply: the
     list must hold exactly the one alarm, "t = 30 (step 2)". Selecting it must move
     ParaView's animation there (the Current Time toolbar's step index 2: t = 30), and Edit >
     Undo (one step: the filter stays) must bring the animation back to t = 10 (index 0). The
     step index is the one widget of that toolbar that ParaView 5.11 and 5.13 share (5.13
     replaced the time line edit, timeValue, by a combo box). Note: the
     Undo check also passed with the dock's SCOPED_UNDO_SET removed (ParaView records the scene's
     AnimationTime change itself); the dock's set only names the step. -->
<pqevents>
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TimeSection/TimeAlarm/AlarmEmpty" property="text" arguments="No Temporal Sonification: add one (Filters &gt; Sonification) on data with time steps to list the steps whose sound changes." />
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/alarm_series.pvd" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Sonification" command="activate" arguments="TemporalSonification" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TimeSection/TimeAlarm/AlarmSource" property="text" arguments="Alarms of TemporalSonification1" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TimeSection/TimeAlarm/AlarmList" property="modelRowCount" arguments="1" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TimeSection/TimeAlarm/AlarmList" property="modelItemData" arguments="0.0,t = 30 (step 2)" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TimeSection/TimeAlarm/AlarmEmpty" property="visible" arguments="false" />
  <pqcheck object="pqClientMainWindow/currentTimeToolbar/AnimationTimeWidget/timestepValue" property="value" arguments="0" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TimeSection/TimeAlarm/AlarmList" command="setCurrent" arguments="0.0" />
  <pqcheck object="pqClientMainWindow/currentTimeToolbar/AnimationTimeWidget/timestepValue" property="value" arguments="2" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menu_Edit" />
  <pqevent object="pqClientMainWindow/menubar/menu_Edit" command="activate" arguments="actionEditUndo" />
  <pqcheck object="pqClientMainWindow/currentTimeToolbar/AnimationTimeWidget/timestepValue" property="value" arguments="0" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TimeSection/TimeAlarm/AlarmList" property="modelRowCount" arguments="1" />
</pqevents>
