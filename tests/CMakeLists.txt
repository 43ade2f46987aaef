find_package(Catch2 2 REQUIRED)
include(Catch)

# Catch2's runner, shared by both test executables.
add_library(catch_main OBJECT catch_main.cpp)
target_link_libraries(catch_main PUBLIC Catch2::Catch2)
# The runner only parses options and prints: unoptimised, it compiles in three
# quarters of the time of -O1.
target_compile_options(catch_main PRIVATE $<$<CONFIG:Release>:-O0>)

# Engine unit and physics tests: Catch2, one ctest entry per TEST_CASE.
file(GLOB SPHLUA_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(unit_tests ${SPHLUA_UNIT_TESTS})
target_link_libraries(unit_tests PRIVATE sphlua_engine hdf5::hdf5 catch_main)
# The tests' own code, the pair-loop templates they instantiate included,
# builds at -O1: a third less compile time, and its speed does not matter.
sphlua_optimise_lightly(unit_tests)
# Eight test files to a unit: the engine's headers, Catch2's templates and
# the instantiations the files share are compiled once per unit instead of
# once per file (about half the CPU time of the files compiled alone). A
# test file keeps its own functions and constants in an anonymous namespace,
# so two files of a unit must not give one the same name (a compile error
# says which).
set_target_properties(unit_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
catch_discover_tests(unit_tests TEST_PREFIX "unit: " PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1" LABELS fast)
# Catch2's single header and Eigen are most of each test file's compile
# time: parsed once per target.
target_precompile_headers(unit_tests PRIVATE <catch2/catch.hpp> <Eigen/Dense>)

# Lua-layer tests (binding, option checking, decks end to end).
file(GLOB SPHLUA_LUA_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lua/*.cpp)
if(SPHLUA_LUA_TESTS)
  add_executable(lua_tests ${SPHLUA_LUA_TESTS})
  target_link_libraries(lua_tests PRIVATE sphlua_lua catch_main)
  # The Lua-layer tests drive the libraries, which do the work; their own
  # code (Catch2's assertions, json, Lua calls) builds unoptimised: a third
  # less compile time than -O1, and the tests run as fast.
  target_compile_options(lua_tests PRIVATE $<$<CONFIG:Release>:-O0>)
  # eight files to a unit, as unit_tests
  set_target_properties(lua_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  target_precompile_headers(lua_tests PRIVATE <catch2/catch.hpp> <nlohmann/json.hpp> <lua.hpp> <Eigen/Core> <filesystem> <string> <vector>)
  target_compile_definitions(lua_tests PRIVATE
    SPHLUA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SPHLUA_EXE="$<TARGET_FILE:sphlua>")
  catch_discover_tests(lua_tests TEST_PREFIX "lua: " PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1" LABELS fast)
endif()

# Deck-level regression tests (run the executable on decks).
include(${CMAKE_CURRENT_SOURCE_DIR}/regression/decks.cmake OPTIONAL)

# Exact solutions of tools/exact/ and the snapshot measurement.
include(${CMAKE_CURRENT_SOURCE_DIR}/regression/exact.cmake)

# The accuracy-against-cost study, --quick (tools/study.py).
include(${CMAKE_CURRENT_SOURCE_DIR}/regression/study.cmake)

# The installed package and the examples against it (tests/install/).
include(${CMAKE_CURRENT_SOURCE_DIR}/install/install.cmake)

# The documentation and tools/plot (tests/docs/).
include(${CMAKE_CURRENT_SOURCE_DIR}/docs/docs.cmake)

# ctest runs tests side by side (-j2): one engine thread each, so that they do
# not oversubscribe the cores (OpenMP threads spin at barriers). The tests of
# threading and of --threads set their own thread count.
get_property(SPHLUA_DIR_TESTS DIRECTORY PROPERTY TESTS)
if(SPHLUA_DIR_TESTS)
  set_tests_properties(${SPHLUA_DIR_TESTS} PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
endif()
# Faults: guards, checkpoint/restart, output faults (tests/faults/).
include(${CMAKE_CURRENT_SOURCE_DIR}/faults/faults.cmake)

# The docs that are generated from the code agree with it.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME "docs: fields.md, models.md and the fuzz dictionary are what sphlua --list-fields and --list-models print"
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/reference_docs --exe $<TARGET_FILE:sphlua> --check)

# Tiers (ctest -L): "fast", the unit and Lua-layer tests (catch_discover_tests
# above; about a minute with -j2), to run while working; "deck", whole decks
# and tools run as a user runs them; "slow", the deck runs of more than about
# 15 s. CI runs them all.
get_property(SPHLUA_DIR_TESTS DIRECTORY PROPERTY TESTS)
set_tests_properties(${SPHLUA_DIR_TESTS} PROPERTIES LABELS deck)
set_tests_properties(
  "deck: plate, gradient correction and rigid clamp (dx 2 mm)"
  "deck: rings with artificial stress"
  "deck: plate (coarse, gradient correction), correction off"
  "deck: plate (coarse, gradient correction), correction conservative"
  PROPERTIES LABELS slow COST 60)
# The next longest (10 to 25 s): started early too, so that with -j2 the
# suite does not end on one long test with the other core idle. (ctest
# learns the costs of a build tree's last run; a fresh tree has none.)
set_tests_properties(
  "deck: rings without artificial stress"
  "deck: taylor3d (coarse) runs to rest"
  "deck: parkes AV off at V0 = 5"
  "deck: parkes AV off at V0 = 10"
  PROPERTIES COST 20)

# Decks and command lines meant to break sphlua (tests/hostile/).
include(${CMAKE_CURRENT_SOURCE_DIR}/hostile/hostile.cmake)
