<?xml version="1.0" ?>
<!-- Tutorial 3: the state of the vortex demo (Data/vortex_demo.pvsm, given to paraview as its
     state), its Fig6 layout: 24 parallel rays over the slice by note, and their sound matrix;
     the dock lists the one Ray Sonification of the state (SoundMatrix: the probes are not
     rays of the dock). -->
<pqevents>
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_tabbar" command="set_tab_with_text" arguments="Fig6" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/RayList" property="modelRowCount" arguments="1" />
</pqevents>
