# SonicVolume::Superconductor: the case study of the paper's section 4 (issue 6). Vortex
# lattice models and the TDGL relaxation (VortexLattice.h: the generators in VortexLattice, the
# lattice geometry and lowest-Landau-level sum in VortexLatticeGeometry, gauges, links and the
# supercurrent in VortexGauge, the relaxation in VortexTDGL), vortex detection with scan guidance
# (VortexDetection), and the symmetry probe's comparison of two rays (SymmetryProbe). Plain
# C++17, no VTK, over the core.
add_library(SonicVolumeSuperconductor STATIC
  SymmetryProbe.cxx
  SymmetryProbe.h
  VortexDetection.cxx
  VortexDetection.h
  VortexGauge.cxx
  VortexLattice.cxx
  VortexLattice.h
  VortexLatticeDetail.h
  VortexLatticeGeometry.cxx
  VortexTDGL.cxx)
add_library(SonicVolume::Superconductor ALIAS SonicVolumeSuperconductor)
target_include_directories(SonicVolumeSuperconductor PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
set_target_properties(SonicVolumeSuperconductor PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(SonicVolumeSuperconductor PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
target_link_libraries(SonicVolumeSuperconductor PUBLIC SonicVolume::Core)
# The steps of the Vortex Lattice source (LatticeSampling) and of Vortex Detection on one plane
# (VortexPlaneDetection) between the VTK adapters' properties and outputs (issue 15).
target_sources(SonicVolumeSuperconductor PRIVATE
  LatticeSampling.cxx
  LatticeSampling.h
  VortexPlaneDetection.cxx
  VortexPlaneDetection.h)
