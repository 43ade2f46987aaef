# sphlua_engine: the SPH engine. It never includes Lua (checked below).
file(GLOB_RECURSE SPHLUA_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sphlua_engine STATIC ${SPHLUA_ENGINE_SOURCES})
target_include_directories(sphlua_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sphlua_engine
  PUBLIC Eigen3::Eigen
  PRIVATE hdf5::hdf5 nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(sphlua_engine PUBLIC SPHLUA_VERSION="${PROJECT_VERSION}")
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
