# The exact solutions of tools/exact/ (Riemann, Noh, Sedov, contact) against
# properties a wrong solver cannot meet, and the snapshot measurement against
# synthetic snapshots made from them (check_exact.py; seconds). Debian's
# python3 with numpy, scipy and h5py (tools/bootstrap.sh) runs them.
find_program(SPHLUA_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SPHLUA_SYSTEM_PYTHON)
  set(SPHLUA_SYSTEM_PYTHON /usr/bin/python3)
endif()
foreach(group riemann noh sedov contact measure)
  add_test(NAME "exact: ${group}"
    COMMAND ${SPHLUA_SYSTEM_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_exact.py ${group})
endforeach()
