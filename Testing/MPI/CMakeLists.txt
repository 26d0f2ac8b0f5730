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

# Sound Matrix Chords (issue 16): rank 1's empty sound matrix gives empty outputs, no error;
# the fetched chords equal the serial ones bit for bit.
add_test(NAME MPI.SoundMatrixChords
  COMMAND "${SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/test_chords_distributed.py"
          "${PVBATCH_EXECUTABLE}" "${MPIEXEC_PROGRAM}" "${SONICVOLUME_PLUGIN_FILE}"
          "${CMAKE_CURRENT_BINARY_DIR}/chords")
set_tests_properties(MPI.SoundMatrixChords PROPERTIES TIMEOUT 600 RUN_SERIAL ON LABELS mpi)
# Issue 14: the range over all time steps, reduced over the ranks (time_range_job.py).
add_test(NAME MPI.TimeRange
  COMMAND "${SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/test_time_range.py"
          "${PVBATCH_EXECUTABLE}" "${MPIEXEC_PROGRAM}" "${SONICVOLUME_PLUGIN_FILE}"
          "${CMAKE_CURRENT_BINARY_DIR}/time-range")
set_tests_properties(MPI.TimeRange PROPERTIES TIMEOUT 600 RUN_SERIAL ON LABELS mpi)

# Issue 14: Temporal Sonification over a .pvd series, each step split across 2 ranks: the same
# steps table and audio as serial pvbatch (test_temporal_distributed.py); the series is written
# by the serial run with Testing/Python/temporal_series.py.
add_test(NAME MPI.TemporalSonification
  COMMAND "${SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/test_temporal_distributed.py"
          "${PVBATCH_EXECUTABLE}" "${MPIEXEC_PROGRAM}" "${SONICVOLUME_PLUGIN_FILE}"
          "${CMAKE_CURRENT_BINARY_DIR}/temporal" "${PROJECT_SOURCE_DIR}/Testing/Python")
set_tests_properties(MPI.TemporalSonification PROPERTIES TIMEOUT 600 RUN_SERIAL ON LABELS mpi)
# Voices (issue 16): NumberOfVoices > 1 under MPI is an error on every rank, with the field
# voice's audio and no hang; one voice then gives the same modes and audio.
add_test(NAME MPI.RaySonificationVoices
  COMMAND "${MPIEXEC_PROGRAM}" --allow-run-as-root --oversubscribe -np 2 "${PVBATCH_EXECUTABLE}"
          --mpi --symmetric --dr "${CMAKE_CURRENT_SOURCE_DIR}/voices_distributed.py"
          "${SONICVOLUME_PLUGIN_FILE}")
set_tests_properties(MPI.RaySonificationVoices PROPERTIES TIMEOUT 300 RUN_SERIAL ON LABELS mpi)
# Run-length (gradient) queries: slow and fast ramps whose runs the piece border cuts.
add_test(NAME MPI.NotePatternQuery.RunLengths
  COMMAND "${SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/run_length_distributed.py"
          "${PVBATCH_EXECUTABLE}" "${MPIEXEC_PROGRAM}" "${SONICVOLUME_PLUGIN_FILE}"
          "${CMAKE_CURRENT_BINARY_DIR}/runlength")
set_tests_properties(MPI.NotePatternQuery.RunLengths PROPERTIES TIMEOUT 600 RUN_SERIAL ON LABELS mpi)
