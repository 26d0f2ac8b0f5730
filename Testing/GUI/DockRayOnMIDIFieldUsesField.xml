<?xml version="1.0" ?>
<!-- GUI test: New Ray on a MIDI Field sonifies the field that MIDI Field mapped. Wavelet,
     MIDI Field (of RTData), Apply, New Ray: the ray's Scalars must be RTData, not MIDIKey (the
     MIDI Field's active scalars, which the ray would map again as values: the piano's value
     ranges then read in key units). -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Sonification" command="activate" arguments="MIDIField" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/NewRay" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock" property="selectedRayScalars" arguments="RTData" />
</pqevents>
