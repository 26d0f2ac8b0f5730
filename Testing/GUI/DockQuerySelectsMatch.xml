<?xml version="1.0" ?>
<!-- GUI test: choosing a match in the dock's list marks it and frames it with its
     surroundings. Data/planted.vti (C5 E5 G5 planted along y in the columns x = 5 and 6), the
     query "C5 E5 G5", then the second match of the list: it must be marked (markedMatch reads
     the view's renderer), the other matches drawn as outlines, and the camera must frame at
     least half of the field around it. The baseline shows the yellow box of the chosen
     column (it covers most of the other, adjacent one) over the field slice; the old dock
     zoomed onto the match until the view was solid magenta. -->
<pqevents>
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/planted.vti" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery/PatternText" command="set_string" arguments="C5 E5 G5" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery/RunQuery" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery" property="markedMatch" arguments="-1" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery/Matches" command="setCurrent" arguments="1.0" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery" property="markedMatch" arguments="1" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery" property="matchesInView" arguments="true" />
</pqevents>
