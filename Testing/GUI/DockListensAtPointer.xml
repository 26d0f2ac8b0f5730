<?xml version="1.0" ?>
<!-- GUI test: listening at the pointer. Data/ramp.vti (f = x on a 15^3 grid, made by
     Data/make_ramp.py) shown as its middle Slice (image data: a texture ParaView's picking does
     not see, intersected with the view ray), New Ray (its mapping, C major over two octaves of
     the range 0..14, names the notes: degree floor(f)), "Listen at the pointer" on. Eleven hovers
     at the centres of degrees 0..7 along a row, three of them twice within a degree (0.01 of the
     view's width, a quarter unit of x): eight keys, eight strikes. Then ramp.vti selected in the
     Pipeline Browser and shown as Surface (image data: where the view ray enters its box), two
     hovers; then Extract Surface of it (polydata, shown instead: ParaView's own hardware
     picking of the face at z = 14) and four hovers at x = 2.7, 3.8, 5.3 and 6.4 (the face is
     nearer than the slice: its x spreads wider); then a burst back over three keys without a
     pause (the strike-rate bound: a key passed over within 50 ms may be dropped, the last one
     must sound); then ramp.vti shown as Volume (the default opacity ramp: 0 at f = 0; ParaView's "are you
     sure?" prompt is skipped, DASHBOARD_TEST_FROM_CTEST being set) and two
     hovers: the first visible point along the view ray is where it enters the block, z = 14. The
     player is the real-time loopback device: check_pointer_notes.py checks every strike's value
     against f = x at its point, its key against the closed-form mapping, no strike of a key just
     struck, at most one strike every 50 ms, and each note's pitch in what was played. -->
<pqevents>
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/ramp.vti" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/representationToolbar/displayRepresentation/comboBox" command="activated" arguments="Slice" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/NewRay" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/LiveSection/LiveSound/Pointer" command="set_boolean" arguments="true" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.240,0.300,0,0,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="150" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.250,0.300,0,0,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="150" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.280,0.300,0,0,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="150" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.320,0.300,0,0,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="150" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.330,0.300,0,0,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="150" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.360,0.300,0,0,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="150" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.400,0.300,0,0,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="150" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.440,0.300,0,0,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="150" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.450,0.300,0,0,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="150" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.480,0.300,0,0,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="150" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.520,0.300,0,0,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="150" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mousePress" arguments="1,1,0,60,8,/0:0/0:0" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mouseRelease" arguments="1,0,0,60,8,/0:0/0:0" />
  <pqevent object="pqClientMainWindow/representationToolbar/displayRepresentation/comboBox" command="activated" arguments="Surface" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="300" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.300,0.350,0,0,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="200" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.420,0.350,0,0,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="200" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Alphabetical" command="activate" arguments="DataSetSurfaceFilter" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="300" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.300,0.350,0,0,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="200" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.350,0.350,0,0,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="200" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.420,0.350,0,0,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="200" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.470,0.350,0,0,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="200" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.420,0.350,0,0,0)" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.350,0.350,0,0,0)" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.300,0.350,0,0,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="300" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mousePress" arguments="1,1,0,60,8,/0:0/0:0" />
  <pqevent object="pqClientMainWindow/pipelineBrowserDock/pipelineBrowser" command="mouseRelease" arguments="1,0,0,60,8,/0:0/0:0" />
  <pqevent object="pqClientMainWindow/representationToolbar/displayRepresentation/comboBox" command="activated" arguments="Volume" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="500" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.350,0.350,0,0,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="200" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.470,0.350,0,0,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="200" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/LiveSection/LiveSound/PointerNote" property="visible" arguments="true" />
</pqevents>
