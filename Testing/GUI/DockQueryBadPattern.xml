<?xml version="1.0" ?>
<!-- GUI test: a pattern the filter cannot parse shows the filter's own error under the
     pattern field, not a match count. Wavelet, MIDI Field, then "C4 H4 E4" and Run: the
     error line must read the core parser's message for token 2 (the same text as the Note
     Pattern Query's PatternError property in pvpython), and the match count "no search". -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Sonification" command="activate" arguments="MIDIField" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery/PatternText" command="set_string" arguments="C4 H4 E4" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery/RunQuery" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery/PatternError" property="text" arguments="unknown note 'H4' at token 2 (character 4) (expected a note name in scientific pitch notation such as C4, Bb3 or F#2, or a MIDI key 0..127)." />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery/MatchCount" property="text" arguments="no search" />
</pqevents>
