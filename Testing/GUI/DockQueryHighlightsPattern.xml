<?xml version="1.0" ?>
<!-- GUI query test: open Data/planted.vti (a field with the pattern C5 E5 G5 planted along y in
     the columns x = 5 and 6 only), type "C5 E5 G5" into the dock's query, Run. The dock applies a
     Note Pattern Query (scan along y, the default), hides the field, shows it as a translucent
     slice and the matched voxels (a threshold of PatternMatch) in magenta over it: the baseline
     shows the two highlighted columns, y = 3..11, and no other magenta. -->
<pqevents>
  <pqevent object="pqClientMainWindow/MainControlsToolbar/actionOpenData" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/FileOpenDialog" command="filesSelected" arguments="$PARAVIEW_DATA_ROOT/planted.vti" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery/PatternText" command="set_string" arguments="C5 E5 G5" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/QuerySection/NoteQuery/RunQuery" command="activate" arguments="" />
</pqevents>
