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

# decks/sod.lua at its 400 particles: its Lua Riemann solver and its L1
# errors and shock position against tools/exact (check_sod.py), and the
# accuracy it reaches with AV alone (bounds: check_summary.py below).
set(SOD_OUT ${CMAKE_BINARY_DIR}/test-out/sod)
add_test(NAME "deck: sod shock tube runs" COMMAND sphlua ${PROJECT_SOURCE_DIR}/decks/sod.lua --out ${SOD_OUT})
set_tests_properties("deck: sod shock tube runs" PROPERTIES FIXTURES_SETUP sod_run)
add_test(NAME "exact: sod deck's solver and metrics against tools/exact"
  COMMAND ${SPHLUA_SYSTEM_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_sod.py ${SOD_OUT})
set_tests_properties("exact: sod deck's solver and metrics against tools/exact" PROPERTIES FIXTURES_REQUIRED sod_run)
# Sod at 400 particles with AV alone (alpha 1, beta 2, hdx 2.5: the deck's
# header says why): L1 density error below 1 % of the left state and the
# shock within 1 % of the domain (measured 0.88 % and -0.29 %).
add_test(NAME "deck: sod with AV alone within 1 % (L1 density, shock position)"
  COMMAND ${SPHLUA_SYSTEM_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_summary.py S=${SOD_OUT}/summary.json
    "S.l1_rho_rel < 0.01" "abs(S.shock_position_err) < 0.01" "S.particles == 400" "S.t_final >= 0.2 * (1 - 1e-12)")
set_tests_properties("deck: sod with AV alone within 1 % (L1 density, shock position)" PROPERTIES FIXTURES_REQUIRED sod_run)
