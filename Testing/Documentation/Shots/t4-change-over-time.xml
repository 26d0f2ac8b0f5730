<?xml version="1.0" ?>
<!-- Tutorial 4: a four-step series (alarm_series.pvd, the field on the ray changes at t = 30
     only), Temporal Sonification with its defaults: the dock's Time section lists the one
     alarm, selected (which moves the animation there: GUI.DockListsAlarms checks the time
     toolbar, whose widgets differ between ParaView 5.11 and 5.13). -->
<pqevents>
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/alarm_series.pvd" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Sonification" command="activate" arguments="TemporalSonification" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TimeSection/TimeAlarm/AlarmList" property="modelItemData" arguments="0.0,t = 30 (step 2)" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TimeSection/TimeAlarm/AlarmList" command="setCurrent" arguments="0.0" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TimeSection/TimeAlarm/AlarmList" property="currentRow" arguments="0" />
</pqevents>
