<?xml version="1.0" ?>
<!-- GUI test: the default ray is not hidden inside an opaque surface. Wavelet shown as a
     Surface (opaque), New Ray: the ray runs along the data's diagonal, inside it, so the
     Wavelet's surface is made translucent in the same step (its representation's opacity
     0.35, read from the view), and the Rays status says why. The old dock left the view
     showing the opaque surface only. (No image comparison: ParaView's tolerant image metric
     reads 0 between the opaque and the translucent grey.) -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/representationToolbar/displayRepresentation/comboBox" command="set_string" arguments="Surface" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/NewRay" command="activate" arguments="" />
  <!--NEG--><pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/RayStatus" property="text" arguments="Ray 1 created on Wavelet1 (made translucent, so that the ray inside it shows)." />
  <pqcheck object="pqClientMainWindow/pqSonificationDock" property="selectedRayInputOpacity" arguments="0.35" />
</pqevents>
