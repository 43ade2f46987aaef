# The hostile battery: decks and command lines meant to break sphlua, one
# ctest per case file (tests/hostile/cases/*.lua; run_case.py says what each
# must do). Also run under the asan preset: ctest --preset asan -R hostile
set(HOSTILE ${CMAKE_CURRENT_LIST_DIR})
file(GLOB SPHLUA_HOSTILE_CASES CONFIGURE_DEPENDS ${HOSTILE}/cases/*.lua)
foreach(case IN LISTS SPHLUA_HOSTILE_CASES)
  get_filename_component(name ${case} NAME_WE)
  add_test(NAME "hostile: ${name}"
    COMMAND ${Python3_EXECUTABLE} ${HOSTILE}/run_case.py $<TARGET_FILE:sphlua> ${case} ${CMAKE_BINARY_DIR}/test-out/hostile)
  set_tests_properties("hostile: ${name}" PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1" LABELS "deck;hostile")
endforeach()
