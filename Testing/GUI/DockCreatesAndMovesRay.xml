<?xml version="1.0" ?>
<!-- GUI test of the Sonification dock: Wavelet, then New Ray in the dock (a Ray Sonification on
     the active source, applied and shown at once), then the X snap button (the ray along x
     through the focal point). The render view is compared with Baseline/DockCreatesAndMovesRay.png. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/NewRay" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/SnapX" command="activate" arguments="" />
</pqevents>
