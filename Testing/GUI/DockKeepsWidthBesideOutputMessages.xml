<?xml version="1.0" ?>
<!-- GUI test: other docks never squeeze the Sonification dock. At ParaView's default window
     size (1152 x 762 on the 1280 x 1024 Xvfb screen), Wavelet and New Ray, then View > Output
     Messages (a bottom dock about 680 px wide): the window must stay 1152 px wide, the dock
     its width, and every control of the dock reachable without horizontal scrolling
     (unreachableControls: the piano and Play / Pause were cut off behind a horizontal scroll
     bar when the dock was squeezed to 150 px). Closing Output Messages leaves the same width. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/NewRay" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow" property="width" arguments="1152" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock" property="width" arguments="320" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menu_View" />
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Output Messages" />
  <pqcheck object="pqClientMainWindow/outputWidgetDock" property="visible" arguments="true" />
  <pqcheck object="pqClientMainWindow" property="width" arguments="1152" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock" property="width" arguments="320" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock" property="unreachableControls" arguments="all reachable" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menu_View" />
  <pqevent object="pqClientMainWindow/menubar/menu_View" command="activate" arguments="Output Messages" />
  <pqcheck object="pqClientMainWindow/outputWidgetDock" property="visible" arguments="false" />
  <pqcheck object="pqClientMainWindow" property="width" arguments="1152" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock" property="width" arguments="320" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock" property="unreachableControls" arguments="all reachable" />
</pqevents>
