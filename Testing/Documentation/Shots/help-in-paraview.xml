<?xml version="1.0" ?>
<!-- ParaView's Help with the plugin's pages: a ray's "?" opens its page, the contents list
     SonicVolume, a double click opens the user's guide. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/NewRay" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Help" command="activate" arguments="" />
  <pqcheck object="pqClientMainWindow/pqHelpWindow/1QTextBrowser0" property="documentTitle" arguments="Ray Sonification" />
  <pqcheck object="pqClientMainWindow/pqHelpWindow/contentsDock/1QHelpContentWidget0" property="modelItemData" arguments="@SONICVOLUME_HELP_ROW@.0,SonicVolume" />
  <pqevent object="pqClientMainWindow/pqHelpWindow/contentsDock/1QHelpContentWidget0" command="mousePress" arguments="1,1,0,20,8,/@SONICVOLUME_HELP_ROW@:0" />
  <pqevent object="pqClientMainWindow/pqHelpWindow/contentsDock/1QHelpContentWidget0" command="mouseRelease" arguments="1,0,0,20,8,/@SONICVOLUME_HELP_ROW@:0" />
  <pqevent object="pqClientMainWindow/pqHelpWindow/contentsDock/1QHelpContentWidget0" command="mouseDblClick" arguments="1,1,0,20,8,/@SONICVOLUME_HELP_ROW@:0" />
  <pqcheck object="pqClientMainWindow/pqHelpWindow/1QTextBrowser0" property="source" arguments="qthelp://sonicvolume.org/SonicVolume/README.md" />
</pqevents>
