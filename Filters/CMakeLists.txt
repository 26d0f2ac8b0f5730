# The VTK module SonicVolume::Filters: thin vtkAlgorithm adapters over the plain C++ libraries
# SonicVolume::Core (Filters/Core), SonicVolume::Audio (Filters/Audio) and
# SonicVolume::Superconductor (Filters/Superconductor). Everything here runs on the server (any
# rank count) and links no Qt and no audio device: the client-side player is its own module,
# SonicVolume::Player (Filters/Player), built only with SONICVOLUME_BUILD_PLAYBACK.
set(classes
  vtkMIDIField
  vtkMIDIFileWriter
  vtkMIDIMapping
  vtkNotePatternQuery
  vtkRaySonification
  vtkSpectrogram
  vtkTemporalSonification
  vtkWAVWriter)

# Superconductor case study (issue 6): the vortex lattice source, vortex detection with scan
# guidance, and the symmetry probe.
list(APPEND classes vtkSymmetryProbe vtkVortexDetection vtkVortexLatticeSource)

# The sound matrix played as chords (issue 16).
list(APPEND classes vtkSoundMatrixChords)

# A recorded mapping read back from field data, for the dock's note under the pointer (issue 26).
list(APPEND classes vtkSonicRecordedMapping)

vtk_module_add_module(SonicVolume::Filters
  CLASSES ${classes}
  SOURCES SonicAllCoresScope.cxx SonicLargeArrays.cxx SonicFieldAccess.cxx SonicFieldSampler.cxx
    SonicMappingHolder.cxx SonicQueryOutputs.cxx SonicQueryScan.cxx SonicScanOutputs.cxx
    SonicVortexOutputs.cxx SonicTemporalOutputs.cxx SonicTemporalScan.cxx SonicTimeRangeSweep.cxx
    SonicTimbreFields.cxx
    SonicScanParallel.cxx SonicQueryParallel.cxx SonicQueryExchange.cxx
    SonicVoices.cxx SonicRaySettings.cxx
    SonicFieldMarch.cxx SonicFieldMarchStep.cxx SonicRayCells.cxx
  PRIVATE_HEADERS SonicAllCoresScope.h SonicLargeArrays.h SonicFieldAccess.h SonicFieldSampler.h
    SonicMappingHolder.h SonicQueryOutputs.h SonicQueryScan.h SonicScanOutputs.h
    SonicVortexOutputs.h SonicTemporalOutputs.h SonicTemporalScan.h SonicTimeRangeSweep.h
    SonicTimbreFields.h
    SonicScanParallel.h SonicQueryParallel.h SonicQueryExchange.h
    SonicVoices.h SonicRaySettings.h
    SonicFieldMarch.h SonicFieldMarchBlock.h SonicRayCells.h)

# The plain libraries are linked privately: no VTK consumer sees their headers through this
# module.
vtk_module_link(SonicVolume::Filters PRIVATE SonicVolume::Core SonicVolume::Audio
  SonicVolume::Superconductor)
