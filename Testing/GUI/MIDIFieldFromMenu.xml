<?xml version="1.0" ?>
<!--
  GUI test: Wavelet from Sources > Alphabetical, then MIDI Field from Filters > Sonification
  (the ShowInMenu category of XML/MIDIField.xml), shown as a surface coloured by MIDIKey.

  Use Custom Range is switched on with [40, 160] (RTData spans about 37..277) so that values
  above the range fall back to the tonic (Outside Range = Tonic, the default). The picture
  then has blue islands of key 60 inside the red peak of the wavelet: no colour mapping of
  the raw RTData can produce that, so the baseline tells "filter applied" apart from
  "Wavelet only" by a wide margin (with the default range, MIDIKey is a monotonic step
  function of RTData, and ParaView's tolerant image metric rates the two pictures only
  about 0.8 apart, below any useful threshold).
-->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuFilters" />
  <pqevent object="pqClientMainWindow/menubar/menuFilters/Sonification" command="activate" arguments="MIDIField" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/UseCustomRange/CheckBox" command="set_boolean" arguments="true" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/CustomRange/DoubleLineEdit0" command="set_string" arguments="40" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/scrollArea/qt_scrollarea_viewport/scrollAreaWidgetContents/PropertiesFrame/ProxyPanel/CustomRange/DoubleLineEdit1" command="set_string" arguments="160" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/representationToolbar/displayRepresentation/comboBox" command="set_string" arguments="Surface" />
  <pqevent object="pqClientMainWindow/variableToolbar/displayColor/Variables" command="activated" arguments="MIDIKey" />
</pqevents>
