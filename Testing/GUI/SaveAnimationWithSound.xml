<?xml version="1.0" ?>
<!-- Sonification > Save Animation With Sound: Wavelet, New Ray in the dock (the default ray,
     scan 1 s), then the menu action writes the render view's animation with the ray's audio
     into the test directory; check_saved_video.py checks the file. -->
<pqevents>
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
  <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="RTAnalyticSource" />
  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/NewRay" command="activate" arguments="" />
  <pqevent object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/TransportSection/Transport/ScanDuration" command="set_string" arguments="1" />
  <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSonification" />
  <pqevent object="pqClientMainWindow/menubar/menuSonification" command="activate" arguments="actionSaveAnimationWithSound" />
  <pqevent object="pqClientMainWindow/SaveAnimationWithSoundDialog" command="filesSelected" arguments="$PARAVIEW_TEST_ROOT/SaveAnimationWithSound.mp4" />
</pqevents>
