# sphlua_engine: the SPH engine. It never includes Lua (checked below).
#
# What every part of the engine compiles with (include path, Eigen, OpenMP,
# flags, the version, the effects compiled out), and what users of the
# engine need of it: one interface target the library and its per-dimension
# parts share.
add_library(sphlua_engine_usage INTERFACE)
target_include_directories(sphlua_engine_usage INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphlua_engine_usage INTERFACE Eigen3::Eigen)
target_compile_definitions(sphlua_engine_usage INTERFACE SPHLUA_VERSION="${PROJECT_VERSION}")
# The engine never reads errno after a math function; without this GCC keeps
# a compare and a branch to the library call around every inlined sqrt (one
# per kernel evaluation in the pair filter). sqrt stays correctly rounded:
# results are bitwise the same. On the interface: the pair loops are header
# templates instantiated wherever they are used (tests too).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(sphlua_engine_usage INTERFACE -fno-math-errno)
endif()
if(OpenMP_CXX_FOUND)
  target_link_libraries(sphlua_engine_usage INTERFACE OpenMP::OpenMP_CXX)
endif()

# SPHLUA_WITHOUT="viscosity;xsph;...": a build with those effects compiled out
# (pipeline/compiled_effects.hpp; the order below is its bit order). It exists
# to measure what a disabled effect costs in the full build
# (tools/bench --cases disabled --lean-exe BUILD/sphlua); its tests are not run.
set(SPHLUA_WITHOUT "" CACHE STRING
  "effects compiled out of the engine: strength;viscosity;correction;artificial_stress;xsph;contact;friction")
set(sphlua_effects strength viscosity correction artificial_stress xsph contact friction)
set(sphlua_stripped 0)
foreach(effect IN LISTS SPHLUA_WITHOUT)
  list(FIND sphlua_effects "${effect}" bit)
  if(bit LESS 0)
    message(FATAL_ERROR "SPHLUA_WITHOUT: unknown effect '${effect}' (known: ${sphlua_effects})")
  endif()
  math(EXPR sphlua_stripped "${sphlua_stripped} | (1 << ${bit})")
endforeach()
if(NOT sphlua_stripped EQUAL 0)
  target_compile_definitions(sphlua_engine_usage INTERFACE SPHLUA_STRIPPED_EFFECTS=${sphlua_stripped}u)
  message(STATUS "sphlua: effects compiled out: ${SPHLUA_WITHOUT}")
endif()

# The sources below are compiled once per dimension (SPHLUA_DIM = 1, 2, 3),
# each set into its own object library: the engine and the pass families are
# templates on the dimension, and each of these files instantiates its part
# for one. The units are independent, so they build in parallel, and a
# change to one pass family rebuilds only its three objects.
set(SPHLUA_PER_DIMENSION_SOURCES
  api/engine.cpp
  pipeline/build_pipeline.cpp
  neighbors/neighbour_pass.cpp
  physics/work_pass.cpp
  physics/continuity_pass.cpp
  physics/momentum_pass.cpp
  physics/correction_pass.cpp
  physics/material_passes.cpp
  boundaries/wall_friction.cpp)
file(GLOB_RECURSE SPHLUA_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src IN LISTS SPHLUA_PER_DIMENSION_SOURCES ITEMS models/builtin.cpp)
  list(REMOVE_ITEM SPHLUA_ENGINE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${src})
endforeach()
add_library(sphlua_engine ${SPHLUA_ENGINE_SOURCES})  # shared or static: BUILD_SHARED_LIBS
target_link_libraries(sphlua_engine
  PUBLIC sphlua_engine_usage
  PRIVATE hdf5::hdf5 nlohmann_json::nlohmann_json fmt::fmt)
# The headers nearly every engine file parses (the standard library, Eigen),
# parsed once per target instead of once per file.
set(SPHLUA_ENGINE_PCH <Eigen/Core> <algorithm> <cmath> <functional> <map> <memory> <optional> <string> <vector>)
target_precompile_headers(sphlua_engine PRIVATE ${SPHLUA_ENGINE_PCH})
# What the library's own files do runs once per scene or per output
# (geometry, the model registry, input and output, the checks), never per
# pair or per step of a particle: they build at -O1, about three quarters
# of -O3's compile time, with the same results bitwise (no contraction into
# fused multiply-adds at any level here). What runs per step is in the
# object libraries below, at the build type's level.
sphlua_optimise_lightly(sphlua_engine)
# Eight of those files to a unit (CMake's unity build): the headers and
# instantiations they share are compiled once per unit. Each file keeps
# its own functions and constants in an anonymous namespace, so two files
# of a unit must not give one the same name (a compile error says which).
set_target_properties(sphlua_engine PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
# models/builtin.cpp instantiates the models' per-particle passes (the
# equations of state and the strength models, every step) for the three
# dimensions. Its precompiled header (the standard library and Eigen, at the
# build type's level: GCC takes a unit's optimisation options from the header
# it loads) serves the per-dimension units too, which SPHLUA_DIM does not
# affect: one header built instead of three.
add_library(sphlua_engine_models OBJECT models/builtin.cpp)
target_link_libraries(sphlua_engine_models PRIVATE sphlua_engine_usage)
target_precompile_headers(sphlua_engine_models PRIVATE ${SPHLUA_ENGINE_PCH})
target_sources(sphlua_engine PRIVATE $<TARGET_OBJECTS:sphlua_engine_models>)
foreach(dim 1 2 3)
  add_library(sphlua_engine_${dim}d OBJECT ${SPHLUA_PER_DIMENSION_SOURCES})
  target_compile_definitions(sphlua_engine_${dim}d PRIVATE SPHLUA_DIM=${dim})
  target_link_libraries(sphlua_engine_${dim}d PRIVATE sphlua_engine_usage)
  target_precompile_headers(sphlua_engine_${dim}d REUSE_FROM sphlua_engine_models)
  target_sources(sphlua_engine PRIVATE $<TARGET_OBJECTS:sphlua_engine_${dim}d>)
endforeach()

# The batched kernel (kernels/kernel_batch.cpp) selects between the two
# pieces of the cubic spline; GCC speculates the piece not taken (vectorises
# the loop) only when floating-point operations may not trap. The engine
# installs no trap handlers, and the values are the same. The file does not
# use the precompiled header: GCC takes a unit's optimisation options from
# the header it loads, so with it the flag is silently lost (the loop stays
# scalar, 2.5x the instructions, and the neighbour search a third slower).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # (-O3: the library's other files build at -O1, above; this one is hot)
  set_source_files_properties(kernels/kernel_batch.cpp PROPERTIES
    COMPILE_OPTIONS "$<$<CONFIG:Release>:-O3>;-fno-trapping-math" SKIP_PRECOMPILE_HEADERS ON
    SKIP_UNITY_BUILD_INCLUSION ON)
endif()

# The architecture rule "the engine knows nothing of Lua", enforced at configure time.
file(GLOB_RECURSE SPHLUA_ENGINE_ALL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
foreach(f ${SPHLUA_ENGINE_ALL})
  file(STRINGS ${f} lua_includes REGEX "#include [<\"](lua|lauxlib|lualib)")
  if(lua_includes)
    message(FATAL_ERROR "${f} includes Lua: engine/ must not depend on the Lua layer")
  endif()
endforeach()
