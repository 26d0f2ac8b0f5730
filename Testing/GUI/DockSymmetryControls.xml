<?xml version="1.0" ?>
<!-- GUI test: the Symmetry panel enables only what applies. Wavelet, New Ray (one ray): Other ray
     already lists "Ray 1" (before any play), but Play pair is disabled for "Another ray" (a pair
     needs two rays) and the mirror axis and rotation angle are disabled; for "Its mirror image"
     Play pair and Axis are enabled, Other ray and the rotation angle disabled; for "Its rotation"
     the angle is enabled. Transport: Pause and Stop are disabled while nothing plays. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/NewRay" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/SymmetrySection/Symmetry/OtherRay" property="currentText" arguments="Ray 1" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/SymmetrySection/Symmetry/PlayPair" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/SymmetrySection/Symmetry/MirrorAxis" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/SymmetrySection/Symmetry/RotationAngle" property="enabled" arguments="false" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/SymmetrySection/Symmetry/PairMode" command="set_string" arguments="Its mirror image" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/SymmetrySection/Symmetry/PlayPair" property="enabled" arguments="true" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/SymmetrySection/Symmetry/MirrorAxis" property="enabled" arguments="true" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/SymmetrySection/Symmetry/OtherRay" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/SymmetrySection/Symmetry/RotationAngle" property="enabled" arguments="false" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/SymmetrySection/Symmetry/PairMode" command="set_string" arguments="Its rotation" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/SymmetrySection/Symmetry/RotationAngle" property="enabled" arguments="true" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TransportSection/Transport/Play" property="enabled" arguments="true" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TransportSection/Transport/Pause" property="enabled" arguments="false" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TransportSection/Transport/Stop" property="enabled" arguments="false" />
</pqevents>
