<?xml version="1.0" ?>
<!-- GUI test: a ray's error reaches the dock, next to the rays. A Point Source has no point
     or cell array, so New Ray on it makes Ray Sonification fail with "no scalar array to
     sonify" (vtkErrorMacro). Selecting the Point Source in the Pipeline Browser leaves no ray
     selected: the Rays status is cleared (hidden). Selecting Ray 1 again shows its error
     alone (the stale "created" message is gone). -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="PointSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/NewRay" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mousePress" arguments="1,1,0,60,8,/0:0/0:0" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mouseRelease" arguments="1,0,0,60,8,/0:0/0:0" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/RayStatus" property="visible" arguments="false" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/RayList" command="setCurrent" arguments="0.0" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/RayStatus" property="text" arguments="Ray 1: Error: Ray Sonification: no scalar array to sonify. Choose a point or cell array in 'Scalars'." />
</pqevents>
