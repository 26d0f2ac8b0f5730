<?xml version="1.0" ?>
<!-- Tutorial 5: the state a batch script wrote (Data/batch_sonify.py under pvbatch), opened in
     the GUI as its state: its 16 parallel rays are one Ray Sonification in the dock. -->
<pqevents>
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/RayList" property="modelRowCount" arguments="1" />
  <pqcheck object="pqClientMainWindow/pqSonificationDock/Contents/Scroll/qt_scrollarea_viewport/Body/RaysSection/RayList" property="modelItemData" arguments="0.0,BatchRays" />
</pqevents>
