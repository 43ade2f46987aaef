# sphlua_lua: the deck API (global `sph`) over engine/api. The dependency goes
# one way only: engine/ never includes Lua (checked in engine/CMakeLists.txt).
add_library(sphlua_lua
  api.cpp
  bodies.cpp
  body_lattice.cpp
  body_state.cpp
  checkpoint_binding.cpp
  boundary.cpp
  context.cpp
  convergence.cpp
  convert.cpp
  deck_host.cpp
  deck_runner.cpp
  environment.cpp
  field_list.cpp
  geometry.cpp
  handles.cpp
  hooks.cpp
  host_functions.cpp
  interrupt.cpp
  lua_values.cpp
  materials.cpp
  model_list.cpp
  model_params.cpp
  module.cpp
  options.cpp
  params.cpp
  sandbox.cpp
  planes.cpp
  resources.cpp
  simulation_binding.cpp
  step_view.cpp
  summary.cpp)
# include/: the public headers (sphlua/deck.hpp, sphlua/lua_state.hpp), installed as they are.
target_include_directories(sphlua_lua PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Lua's, fmt's, Eigen's and the standard library's headers, which every
# binding parses, parsed once for the library.
target_precompile_headers(sphlua_lua PRIVATE <lua.hpp> <fmt/format.h> <Eigen/Core>
  <filesystem> <functional> <map> <memory> <optional> <string> <vector>)
# The bindings move values between Lua and the engine once per call; the
# time of a run is the engine's (its libraries build at the build type's
# level) and the Lua interpreter's, so the layer builds at -O1.
sphlua_optimise_lightly(sphlua_lua)
# eight files to a unit, as the engine library's (engine/CMakeLists.txt)
set_target_properties(sphlua_lua PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
# PUBLIC: the tests link only sphlua_lua and use the engine API, Lua and json.
target_link_libraries(sphlua_lua
  PUBLIC sphlua_engine PkgConfig::LUA nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt)

# The executable is a host like any other: the public API and the libraries.
add_executable(sphlua main.cpp)
target_link_libraries(sphlua PRIVATE sphlua_lua CLI11::CLI11)
sphlua_optimise_lightly(sphlua)
set_target_properties(sphlua PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# sphlua.so: require "sphlua" from a stock Lua interpreter. One Lua runs in
# the process: lua5.4 exports its C API, and those symbols take precedence
# over the ones of liblua5.4.so that libsphlua_lua brings (loaded, unused).
# A static build has none: its libraries are not position-independent.
if(BUILD_SHARED_LIBS)
  add_library(sphlua_lua_module MODULE module_entry.cpp)
  target_link_libraries(sphlua_lua_module PRIVATE sphlua_lua)
  set_target_properties(sphlua_lua_module PROPERTIES OUTPUT_NAME sphlua PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/lua/5.4)
endif()
