<?xml version="1.0" ?>
<!-- GUI test (no audio device: the Xvfb session has no sound card and no OpenAL backend is
     configured): Play says why where it was clicked. Wavelet, New Ray, Play at ParaView's
     default window size: the Transport's message must be shown right under the buttons and
     lie in the visible part of the dock (messagesInView; the dock scrolls to it if needed),
     together with Play, Pause and Stop (transportButtonsInView); the old dock
     put it at the foot of the Transport section, below the visible part, while the status
     beside the buttons read "stopped". -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/NewRay" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TransportSection/Transport/Play" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TransportSection/Transport/TransportStatus" property="visible" arguments="true" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock" property="messagesInView" arguments="all in view" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock" property="transportButtonsInView" arguments="true" />
</pqevents>
