# Faults and bad runs (docs/troubleshooting.md): stability guards,
# checkpoint/restart after SIGKILL, output faults. The checks read HDF5 with
# h5py, which Debian's /usr/bin/python3 has (python3-h5py).
set(SPHLUA_H5PY_PYTHON /usr/bin/python3)
set(FAULTS ${CMAKE_CURRENT_LIST_DIR})
set(FOUT ${CMAKE_BINARY_DIR}/test-out/faults)

# Each guard provoked by one case of tests/faults/rod.lua (guards.py lists
# the cases and the diagnosis each must print).
add_test(NAME "faults: each stability guard stops the run with exit 3, a diagnosis and a final snapshot"
  COMMAND ${SPHLUA_H5PY_PYTHON} ${FAULTS}/guards.py $<TARGET_FILE:sphlua> ${FOUT}/guards)

add_test(NAME "faults: SIGKILL mid-run, --restart continues bitwise, and refuses another deck, other parameters or a damaged file"
  COMMAND ${SPHLUA_H5PY_PYTHON} ${FAULTS}/kill_restart.py $<TARGET_FILE:sphlua> ${FOUT}/restart)
add_test(NAME "faults: disk full during snapshots and checkpoints (ulimit -f), earlier output readable"
  COMMAND ${SPHLUA_H5PY_PYTHON} ${FAULTS}/disk_full.py $<TARGET_FILE:sphlua> ${FOUT}/disk_full)
add_test(NAME "faults: runs killed while writing output leave readable snapshots"
  COMMAND ${SPHLUA_H5PY_PYTHON} ${FAULTS}/kill_output.py $<TARGET_FILE:sphlua> ${FOUT}/kill_output)
add_test(NAME "faults: unwritable output directory is refused before the run"
  COMMAND ${SPHLUA_H5PY_PYTHON} ${FAULTS}/unwritable.py $<TARGET_FILE:sphlua> ${FOUT}/unwritable)
set_tests_properties(
  "faults: SIGKILL mid-run, --restart continues bitwise, and refuses another deck, other parameters or a damaged file"
  "faults: runs killed while writing output leave readable snapshots"
  PROPERTIES RUN_SERIAL TRUE)  # they time kills; a parallel heavy test would only slow them

# SIGINT and SIGTERM for real: a graceful stop (exit 6, checkpoint, final
# snapshot, summary "interrupted"), a second signal that ends the process at
# once, and signals outside a run (interrupt.py).
add_test(NAME "faults: SIGINT/SIGTERM stop after the step with a checkpoint, the last snapshot and the summary"
  COMMAND ${SPHLUA_H5PY_PYTHON} ${FAULTS}/interrupt.py $<TARGET_FILE:sphlua> ${FOUT}/interrupt)
set_tests_properties("faults: SIGINT/SIGTERM stop after the step with a checkpoint, the last snapshot and the summary"
  PROPERTIES RUN_SERIAL TRUE)
