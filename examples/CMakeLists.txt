# The C++ examples of docs/embedding.md, built against an installed sphlua
# the way any host project would:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build build-examples && build-examples/rods_sweep decks/rods.lua
cmake_minimum_required(VERSION 3.20)
project(sphlua_examples LANGUAGES CXX)

# In sphlua's own build (add_subdirectory) the targets exist already: the
# benchmarks use the examples built there.
if(NOT TARGET sphlua::lua)
  find_package(sphlua 0.1 REQUIRED)
endif()

# Decks in process: link sphlua::lua (it brings sphlua::engine).
add_executable(rods_sweep cpp/rods_sweep.cpp)
target_link_libraries(rods_sweep PRIVATE sphlua::lua)

# The engine alone, without Lua.
add_executable(scene cpp/scene.cpp)
target_link_libraries(scene PRIVATE sphlua::engine)
