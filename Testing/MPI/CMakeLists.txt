# Distributed = serial: each filter under mpiexec -np 2 pvbatch --mpi --symmetric against serial
# pvbatch, every output compared bit for bit (test_distributed.py says why no tolerance is
# needed). Ray Sonification's distributed test is Python.RaySonificationDistributed.
find_program(PVBATCH_EXECUTABLE pvbatch REQUIRED)
find_program(MPIEXEC_PROGRAM NAMES mpiexec mpirun REQUIRED)
find_program(SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

set(_sonic_mpi_cases
  MIDIField:midi
  NotePatternQuery.X:query-X
  NotePatternQuery.Y:query-Y
  NotePatternQuery.Z:query-Z
  NotePatternQuery.RaysInOnePiece:query-Local
  NotePatternQuery.Arbitrary:query-Arbitrary
  NotePatternQuery.Cells:query-Cells
  NotePatternQuery.Unstructured:query-Unstructured
  VortexLattice:lattice
  VortexLattice.Relaxed:lattice-relaxed
  VortexDetection:detection
  SymmetryProbe:probe)
foreach (entry IN LISTS _sonic_mpi_cases)
  string(REPLACE ":" ";" pair "${entry}")
  list(GET pair 0 name)
  list(GET pair 1 case)
  add_test(NAME MPI.${name}
    COMMAND "${SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/test_distributed.py"
            "${PVBATCH_EXECUTABLE}" "${MPIEXEC_PROGRAM}" "${SONICVOLUME_PLUGIN_FILE}"
            "${CMAKE_CURRENT_BINARY_DIR}/${case}" ${case})
  # Three pvbatch processes, two of them MPI ranks that spin while they wait: alone, so that
  # -j2 on two cores does not starve them.
  set_tests_properties(MPI.${name} PROPERTIES TIMEOUT 600 RUN_SERIAL ON LABELS mpi)
endforeach ()

# Run-length (gradient) queries: slow and fast ramps whose runs the piece border cuts.
add_test(NAME MPI.NotePatternQuery.RunLengths
  COMMAND "${SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/run_length_distributed.py"
          "${PVBATCH_EXECUTABLE}" "${MPIEXEC_PROGRAM}" "${SONICVOLUME_PLUGIN_FILE}"
          "${CMAKE_CURRENT_BINARY_DIR}/runlength")
set_tests_properties(MPI.NotePatternQuery.RunLengths PROPERTIES TIMEOUT 600 RUN_SERIAL ON LABELS mpi)
