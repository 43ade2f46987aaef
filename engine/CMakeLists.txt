# sphlua_engine: the SPH engine. It never includes Lua (checked below).
file(GLOB_RECURSE SPHLUA_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sphlua_engine ${SPHLUA_ENGINE_SOURCES})  # shared or static: BUILD_SHARED_LIBS
target_include_directories(sphlua_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphlua_engine
  PUBLIC Eigen3::Eigen
  PRIVATE hdf5::hdf5 nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(sphlua_engine PUBLIC SPHLUA_VERSION="${PROJECT_VERSION}")
# The engine never reads errno after a math function; without this GCC keeps
# a compare and a branch to the library call around every inlined sqrt (one
# per kernel evaluation in the pair filter). sqrt stays correctly rounded:
# results are bitwise the same. PUBLIC: the pair loops are header templates
# instantiated wherever they are used (tests too).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(sphlua_engine PUBLIC -fno-math-errno)
endif()
# The batched kernel (kernels/kernel_batch.cpp) selects between the two
# pieces of the cubic spline; GCC speculates the piece not taken (vectorises
# the loop) only when floating-point operations may not trap. The engine
# installs no trap handlers, and the values are the same.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(kernels/kernel_batch.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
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
  target_compile_definitions(sphlua_engine PUBLIC SPHLUA_STRIPPED_EFFECTS=${sphlua_stripped}u)
  message(STATUS "sphlua: effects compiled out: ${SPHLUA_WITHOUT}")
endif()
if(OpenMP_CXX_FOUND)
  target_link_libraries(sphlua_engine PUBLIC OpenMP::OpenMP_CXX)
endif()

# The architecture rule "the engine knows nothing of Lua", enforced at configure time.
file(GLOB_RECURSE SPHLUA_ENGINE_ALL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
foreach(f ${SPHLUA_ENGINE_ALL})
  file(STRINGS ${f} lua_includes REGEX "#include [<\"](lua|lauxlib|lualib)")
  if(lua_includes)
    message(FATAL_ERROR "${f} includes Lua: engine/ must not depend on the Lua layer")
  endif()
endforeach()
