# The VTK module SonicVolume::Filters: thin vtkAlgorithm adapters over SonicVolume::Core.
set(classes
  vtkMIDIField
  vtkMIDIFileWriter
  vtkMIDIMapping
  vtkNotePatternQuery
  vtkRaySonification
  vtkWAVWriter)

# The client-side player of audio tables (OpenAL Soft through SonicVolume::Playback).
list(APPEND classes vtkSonicAudioPlayer)

# Superconductor case study (issue 6): the vortex lattice source, vortex detection with scan
# guidance, and the symmetry probe.
list(APPEND classes vtkSymmetryProbe vtkVortexDetection vtkVortexLatticeSource)

vtk_module_add_module(SonicVolume::Filters
  CLASSES ${classes}
  SOURCES SonicAllCoresScope.cxx SonicLargeArrays.cxx SonicMappingAdapter.cxx
    SonicFieldSampler.cxx SonicScanOutputs.cxx SonicScanParallel.cxx
  PRIVATE_HEADERS SonicAllCoresScope.h SonicLargeArrays.h SonicMappingAdapter.h
    SonicFieldSampler.h SonicScanOutputs.h SonicScanParallel.h)

# The core is linked privately: no VTK consumer sees its headers through this module.
vtk_module_link(SonicVolume::Filters PRIVATE SonicVolume::Core)
vtk_module_link(SonicVolume::Filters PRIVATE SonicVolume::Playback)
