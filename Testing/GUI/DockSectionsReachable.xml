<?xml version="1.0" ?>
<!-- GUI test: the Sonification dock at ParaView's default window size, with a ray (so every
     control is enabled and filled) and every section expanded, clips no control. The dock's
     property unreachableControls names each visible control outside its enclosing widget,
     needing horizontal scrolling, or narrower than its text ("Remov", "Run quer"); it must
     read "all reachable". The headers must be expanded and every section shown. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/NewRay" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysHeader" property="checked" arguments="true" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/LegendHeader" property="checked" arguments="true" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TransportHeader" property="checked" arguments="true" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/LiveHeader" property="checked" arguments="true" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TimeHeader" property="checked" arguments="true" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QueryHeader" property="checked" arguments="true" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/SymmetryHeader" property="checked" arguments="true" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection" property="visible" arguments="true" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/LegendSection" property="visible" arguments="true" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TransportSection" property="visible" arguments="true" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/LiveSection" property="visible" arguments="true" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TimeSection" property="visible" arguments="true" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection" property="visible" arguments="true" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/SymmetrySection" property="visible" arguments="true" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock" property="unreachableControls" arguments="all reachable" />
</pqevents>
