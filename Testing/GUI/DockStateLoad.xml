<?xml version="1.0" ?>
<!-- State round trip, part 2: the client was started with the state saved by part 1. Selecting
     the restored ray in the dock's list (it must be listed: the event fails otherwise) shows its
     line widget; the view must show the ray along z again, from the state alone. -->
<pqevents>
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/RayList" command="setCurrent" arguments="0.0" />
</pqevents>
