# Superconductor case study tests (Filters/Superconductor, issue 6): lattice models, TDGL,
# vortex detection, the symmetry probe's ray comparison. GoogleTest, no VTK.
foreach (name IN ITEMS VortexLattice VortexDetection SymmetryProbe LatticeSampling VortexPlaneDetection)
  add_executable(SonicVolumeSuperconductorTest${name} Test${name}.cxx)
  target_link_libraries(SonicVolumeSuperconductorTest${name} PRIVATE
    SonicVolume::Superconductor GTest::gtest_main)
  gtest_discover_tests(SonicVolumeSuperconductorTest${name} TEST_PREFIX "Superconductor."
    DISCOVERY_TIMEOUT 60)
endforeach ()
