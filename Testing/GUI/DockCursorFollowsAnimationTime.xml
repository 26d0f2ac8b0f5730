<?xml version="1.0" ?>
<!-- GUI test: the playback cursor follows ParaView's animation time. Wavelet, New Ray, snap to X
     (a 20-unit ray, Total Duration 5 s), "Cursor follows animation time" on, then three Next
     Frame steps of the default scene (time 0..1, no time steps of its own, 10 frames: time 1/3).
     The cursor, and the Position label, must then be a third into the 5 s scan: 1.67 s. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/NewRay" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/SnapX" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TransportSection/Transport/FollowAnimationTime" command="set_boolean" arguments="true" />
  <pqevent object="pqClientMainWindow/VCRToolbar/actionVCRNextFrame" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/VCRToolbar/actionVCRNextFrame" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/VCRToolbar/actionVCRNextFrame" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TransportSection/Transport/Position" property="text" arguments="1.67 s of 5.00 s" />
</pqevents>
