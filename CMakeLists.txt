cmake_minimum_required(VERSION 3.20)
project(sphlua VERSION 0.1.0 LANGUAGES C CXX)

# Release unless the user asks otherwise: SPH runs are useless in Debug.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SPHLUA_OPENMP "Use OpenMP threads when available" ON)
option(SPHLUA_WERROR "Treat warnings as errors" OFF)
# The engine and the Lua layer are libraries a host links (cmake/package.cmake
# installs them); OFF builds them static.
option(BUILD_SHARED_LIBS "Build the sphlua libraries shared (OFF: static)" ON)
option(SPHLUA_PYTHON "Build the Python module (import sphlua; needs pybind11)" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wno-unknown-pragmas)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports false positives inside Eigen's fixed-size expression
  # templates (maybe-uninitialized, dangling-pointer on temporaries), and
  # inside libstdc++'s own std::string concatenation at -O3 (restrict,
  # stringop-overflow/-overread, array-bounds: sizes near 2^63 on a path the length
  # check excludes).
  add_compile_options(-Wno-maybe-uninitialized -Wno-dangling-pointer -Wno-restrict -Wno-stringop-overflow -Wno-stringop-overread -Wno-array-bounds)
endif()
# Code whose speed does not matter (the command line, the test harness, the
# Python wrapper: the engine's work is in the libraries) builds at -O1,
# which compiles in about two thirds of the time of -O3.
function(sphlua_optimise_lightly target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>)
  endif()
endfunction()

if(SPHLUA_WERROR)
  add_compile_options(-Werror)
endif()

# Sanitizers and fuzzing (off by default, not in CI; see docs/testing.md and the
# `asan` preset in CMakePresets.json). SPHLUA_SANITIZE: e.g. "address,undefined".
set(SPHLUA_SANITIZE "" CACHE STRING "Build everything with -fsanitize=<this> (e.g. address,undefined)")
option(SPHLUA_FUZZ "Build the libFuzzer targets (tests/fuzz; needs clang)" OFF)
if(SPHLUA_SANITIZE)
  add_compile_options(-fsanitize=${SPHLUA_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${SPHLUA_SANITIZE})
endif()
if(SPHLUA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SPHLUA_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage feedback from the libraries too
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
if(SPHLUA_OPENMP)
  find_package(OpenMP)
endif()

add_subdirectory(engine)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/lua/CMakeLists.txt)
  add_subdirectory(lua)
endif()
if(SPHLUA_PYTHON)
  add_subdirectory(python)
endif()
include(cmake/package.cmake)
add_subdirectory(examples)

include(CTest)
# A build with effects compiled out (SPHLUA_WITHOUT, engine/CMakeLists.txt)
# is a benchmark's baseline: the suite needs every effect, so it is not built.
if(BUILD_TESTING AND NOT SPHLUA_WITHOUT)
  add_subdirectory(tests)
endif()
if(SPHLUA_FUZZ)
  add_subdirectory(tests/fuzz)
  include(${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/restart.cmake)
endif()
