<?xml version="1.0" ?>
<!-- GUI test: a Tolerance query from the dock. Wavelet, MIDI Field (default mapping: C major,
     two octaves from C4), then the dock's query "G4 A4 B4", Match Exact, Tolerance 1, Run.
     The dock's match count must be 107: what the Note Pattern Query proxy gives with
     MatchMode Exact and Tolerance 1 (measured in pvpython on the same pipeline: Exact 0 -> 86,
     Exact 1 -> 107, Transposed 0 -> 264, Transposed 1 -> 1013). The old dock's "Tolerance"
     mode sent enum 2, which the filter clamps to Transposed, and listed 1013. The view shows
     the matched voxels (magenta) over the translucent field slice. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Sonification" command="activate" arguments="MIDIField" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery/PatternText" command="set_string" arguments="G4 A4 B4" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery/MatchMode" command="set_string" arguments="Exact" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery/Tolerance" command="set_int" arguments="1" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery/RunQuery" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery/MatchCount" property="text" arguments="107 match(es)" />
</pqevents>
