<?xml version="1.0" ?>
<!-- GUI test: sound while dragging (scrubbing). Wavelet, New Ray, Snap X (the ray from
     (-10, 0, 0) to (10, 0, 0)); with "Sound while dragging" on (its default), the Point1 handle
     (at 22 % of the view's width, half its height) is dragged up in 20 steps, 60 ms apart, to
     26 % of the height, then released. The player is the real-time loopback device
     (SONICVOLUME_AUDIO_DEVICE), which writes what it played and its render log
     (SONICVOLUME_AUDIO_CAPTURE) when the client exits. After the drag one Edit > Undo,
     and the state saved (only then: ParaView 5.13 empties the undo stack when a state is
     saved): check_scrubbed_drag.py finds the previews' rays following the drag, every
     crossfade within its click bound, and the drag one undo step (the one Undo is back at the
     snapped ray: a drag of several steps would stop on the way, no step would undo the snap);
     the Apply button never lit. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/NewRay" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/SnapX" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/LiveSection/LiveSound/Scrub" property="checked" arguments="true" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.497,0,0,0)" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mousePress" arguments="(0.22,0.497,1,1,0)" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.485,1,1,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="60" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.473,1,1,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="60" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.461,1,1,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="60" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.449,1,1,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="60" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.437,1,1,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="60" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.425,1,1,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="60" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.413,1,1,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="60" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.401,1,1,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="60" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.389,1,1,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="60" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.377,1,1,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="60" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.365,1,1,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="60" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.353,1,1,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="60" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.341,1,1,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="60" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.329,1,1,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="60" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.317,1,1,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="60" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.305,1,1,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="60" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.293,1,1,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="60" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.281,1,1,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="60" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.269,1,1,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="60" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseMove" arguments="(0.22,0.257,1,1,0)" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="60" />
  <pqevent object="pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport" command="mouseRelease" arguments="(0.22,0.257,1,0,0)" />
  <pqcheck object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" property="enabled" arguments="false" />
  <pqevent object="pqClientMainWindow" command="pause" arguments="700" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menu_Edit" />
  <pqevent object="pqClientMainWindow/menubar/menu_Edit" command="activate" arguments="actionEditUndo" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menu_File" />
  <pqevent object="pqClientMainWindow/menubar/menu_File" command="activate" arguments="actionFileSaveServerState" />
  <pqevent object="pqClientMainWindow/FileSaveServerStateDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/DockScrubsWhileDragging.undo1.pvsm" />
</pqevents>
