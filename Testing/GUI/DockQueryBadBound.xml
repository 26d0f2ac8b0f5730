<?xml version="1.0" ?>
<!-- GUI test: a malformed run-length bound shows the parser's message under the pattern
     field, where the user typed it, not a match count. Wavelet, MIDI Field, then
     "C4 E4{3,1} G4" and Run: the error line must read the core parser's message for the
     bounds of token 2 (the same text as PatternError in pvpython), and the match count
     "no search". Also the placeholder text, which shows the syntax. -->
<pqevents>
  <!-- Discoverable: the empty field's placeholder shows the run-length syntax. -->
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery/PatternText" property="placeholderText" arguments="C4 E4 G4  or  60 64 67  or  C4{5,}" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Sonification" command="activate" arguments="MIDIField" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery/PatternText" command="set_string" arguments="C4 E4{3,1} G4" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery/RunQuery" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery/PatternError" property="text" arguments="run-length bounds '{3,1}' of 'E4{3,1}' at token 2 (character 4): the minimum 3 exceeds the maximum 1 (write C4{4} (exactly 4 samples), C4{5,} (at least 5), C4{,2} (at most 2) or C4{3,8})." />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery/MatchCount" property="text" arguments="no search" />
</pqevents>
