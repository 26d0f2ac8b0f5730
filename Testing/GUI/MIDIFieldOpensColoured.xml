<?xml version="1.0" ?>
<!-- GUI test: MIDI Field opens showing its notes. Wavelet (a 3-D image), MIDI Field from
     Filters > Sonification, Apply: the representation toolbar must read Slice (ParaView's
     default for a 3-D image is an uncoloured Outline), coloured by MIDIKey with its legend
     shown; the colour menu lists Solid Color, MIDIKey and RTData only (the 13 MIDI_* field
     arrays that record the mapping are hidden from it); switching to Surface keeps MIDIKey. The baseline (back to Slice) shows the middle slice in
     the note colours with the note-name legend. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Sonification" command="activate" arguments="MIDIField" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/representationToolbar/displayRepresentation/comboBox" property="currentText" arguments="Slice" />
  <pqcheck object="pqClientMainWindow/variableToolbar/displayColor/Variables" property="currentText" arguments="MIDIKey" />
  <pqcheck object="pqClientMainWindow/variableToolbar/displayColor/Variables" property="count" arguments="3" />
  <pqevent object="pqClientMainWindow/representationToolbar/displayRepresentation/comboBox" command="set_string" arguments="Surface" />
  <pqcheck object="pqClientMainWindow/variableToolbar/displayColor/Variables" property="currentText" arguments="MIDIKey" />
  <pqevent object="pqClientMainWindow/representationToolbar/displayRepresentation/comboBox" command="set_string" arguments="Slice" />
</pqevents>
