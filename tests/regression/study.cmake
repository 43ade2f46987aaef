# The accuracy-against-cost study: tools/study.py --quick on the
# shipped decks, then a check of the files and numbers it wrote and that a
# second run finds everything cached. Debian's python3 (matplotlib, h5py from
# tools/bootstrap.sh) runs it; a missing one is a failure, not a skip.
find_program(SPHLUA_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SPHLUA_SYSTEM_PYTHON)
  set(SPHLUA_SYSTEM_PYTHON /usr/bin/python3)
endif()
set(STUDY_OUT ${CMAKE_BINARY_DIR}/study_quick)
set(STUDY_CMD ${SPHLUA_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/tools/study.py --quick --problems P1,P2,P3,P4
  --build ${CMAKE_BINARY_DIR} --out ${STUDY_OUT} --no-peer)

add_test(NAME "study: clean the --quick output" COMMAND ${CMAKE_COMMAND} -E rm -rf ${STUDY_OUT})
set_tests_properties("study: clean the --quick output" PROPERTIES FIXTURES_SETUP study_clean)
add_test(NAME "study: --quick writes tables and plots" COMMAND ${STUDY_CMD})
set_tests_properties("study: --quick writes tables and plots" PROPERTIES
  FIXTURES_REQUIRED study_clean FIXTURES_SETUP study_quick TIMEOUT 300)
# SPEC = problem:options:resolutions per option:largest plausible error
add_test(NAME "study: --quick files, sane numbers, rows, cache"
  COMMAND ${SPHLUA_SYSTEM_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_study.py ${STUDY_OUT}
    P1:noav,av,sr,shepard,cons,mm97,srl,consl:2:0.3 P2:av,sr:1:0.3 P3:av,sr:1:1.0 P4:av,sr:2:0.2
    --rerun ${STUDY_CMD})
set_tests_properties("study: --quick files, sane numbers, rows, cache" PROPERTIES FIXTURES_REQUIRED study_quick)

# What the tools share (tools/sphlua_run.py): sphlua --list-params, the run's
# own cpu_s and max_rss_mb in summary.json, failures with their exit code.
add_test(NAME "tools: --list-params lists a deck's parameters as JSON, summary.json has cpu_s and max_rss_mb"
  COMMAND ${SPHLUA_SYSTEM_PYTHON} ${CMAKE_CURRENT_LIST_DIR}/check_run_module.py $<TARGET_FILE:sphlua>)
