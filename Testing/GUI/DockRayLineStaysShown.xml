<?xml version="1.0" ?>
<!-- GUI test: a ray's Show Line survives selecting another source. Wavelet, New Ray (its line
     widget shown), Wavelet1 clicked in the Pipeline Browser (no ray active: nothing shown),
     then Ray 1 selected in the dock's list: the ray's line widget must be shown again (rayLineShown reads the Properties panel's widget). In
     ParaView 5.11 the panel deselects the widget before hiding it, so the widget took
     "hidden" for the user's choice and came back with Show Line unticked. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/NewRay" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock" property="rayLineShown" arguments="true" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mousePress" arguments="1,1,0,60,8,/0:0/0:0" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mouseRelease" arguments="1,0,0,60,8,/0:0/0:0" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock" property="rayLineShown" arguments="false" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/RayList" command="setCurrent" arguments="0.0" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock" property="rayLineShown" arguments="true" />
</pqevents>
