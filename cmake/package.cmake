# What `cmake --install` puts under a prefix, and what a host gets from it:
#   lib/libsphlua_engine.so.*, lib/libsphlua_lua.so.*  (or .a with -DBUILD_SHARED_LIBS=OFF)
#   include/sphlua/...                                  the public headers, nothing else
#   lib/cmake/sphlua/                                   find_package(sphlua): sphlua::engine, sphlua::lua
#   lib/pkgconfig/sphlua.pc                             pkg-config --cflags --libs sphlua
#   bin/sphlua, lib/lua/5.4/sphlua.so, the Python module (python/CMakeLists.txt)
#
# The public surface is the engine's API (a scene as plain data, the
# simulation and its step view, shapes and the lattice fill, the thread
# count) and the Lua layer's host API (lua/include/sphlua/). The pass
# machinery, the particle storage, Eigen, HDF5, Lua's headers, fmt and json
# are not in it: a host compiles with nothing but include/ and the standard
# library. The build tree keeps its own usage requirements (the tests include
# the internals); sphlua_public_interface() below rewrites what the exported
# targets promise, so the engine's and the Lua layer's CMakeLists stay as
# they are.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The engine's headers that are public, by their path under engine/. They
# are installed under include/sphlua/ with the same relative paths, so that
# their includes of each other (quoted, relative to their own directory)
# resolve the same in the source tree and in the installed one.
set(SPHLUA_PUBLIC_ENGINE_HEADERS
  api/scene.hpp
  api/run_stats_fields.hpp
  api/simulation.hpp
  geometry/shape.hpp
  models/parameters.hpp
  parallel/threads.hpp)

set(SPHLUA_PUBLIC_INCLUDE ${CMAKE_BINARY_DIR}/include)
# The build tree sees the public headers where a host sees them installed:
# <sphlua/api/simulation.hpp> forwards to engine/api/simulation.hpp.
foreach(header IN LISTS SPHLUA_PUBLIC_ENGINE_HEADERS)
  file(CONFIGURE OUTPUT ${SPHLUA_PUBLIC_INCLUDE}/sphlua/${header}
       CONTENT "// Generated (cmake/package.cmake): the build tree's view of an installed header.\n#include \"${PROJECT_SOURCE_DIR}/engine/${header}\"\n"
       @ONLY)
endforeach()
configure_file(${CMAKE_CURRENT_LIST_DIR}/version.hpp.in ${SPHLUA_PUBLIC_INCLUDE}/sphlua/version.hpp @ONLY)
target_include_directories(sphlua_engine PUBLIC $<BUILD_INTERFACE:${SPHLUA_PUBLIC_INCLUDE}>)

# The shared object's version: the project's. While the major version is 0,
# a minor release may change the ABI, so the soname carries major.minor.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(SPHLUA_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
  set(SPHLUA_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()
set_target_properties(sphlua_engine PROPERTIES EXPORT_NAME engine VERSION ${PROJECT_VERSION} SOVERSION ${SPHLUA_SOVERSION})
set_target_properties(sphlua_lua PROPERTIES EXPORT_NAME lua VERSION ${PROJECT_VERSION} SOVERSION ${SPHLUA_SOVERSION})
add_library(sphlua::engine ALIAS sphlua_engine)
add_library(sphlua::lua ALIAS sphlua_lua)

# The engine's parts: the library and the object libraries it is built from
# (engine/CMakeLists.txt), whatever they are called. In a shared build they
# are all position-independent, and compiled so that a shared engine runs as
# fast as a static one (tools/bench --vs-exe; figures in docs/embedding.md):
# the pair loops keep per-thread scratch buffers (thread_local,
# parallel/pair_loop.hpp), and in a shared object the default TLS model calls
# __tls_get_addr at every access, inside the loops (3-D bar, 1e4 particles:
# +16 % executed instructions); initial-exec makes each access a load. It
# needs static TLS room when the library is dlopen'ed (the Lua and Python
# modules), which glibc reserves for tens of bytes like these.
# -fno-semantic-interposition: calls within the library bind directly, as in
# an executable (nothing interposes the engine's functions).
get_property(sphlua_engine_parts DIRECTORY ${PROJECT_SOURCE_DIR}/engine PROPERTY BUILDSYSTEM_TARGETS)
foreach(part IN LISTS sphlua_engine_parts)
  get_target_property(type ${part} TYPE)
  if(BUILD_SHARED_LIBS AND type MATCHES "^(OBJECT|STATIC|SHARED)_LIBRARY$")
    set_target_properties(${part} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
      target_compile_options(${part} PRIVATE -ftls-model=initial-exec -fno-semantic-interposition)
    endif()
  endif()
endforeach()

# Installed binaries find the libraries next to them (lib/ relative to bin/,
# lib/lua/5.4/ and the Python directory): the prefix can be moved.
function(sphlua_relative_rpath target from_dir)
  file(RELATIVE_PATH rel /${from_dir} /${CMAKE_INSTALL_LIBDIR})
  set_target_properties(${target} PROPERTIES INSTALL_RPATH "$ORIGIN/${rel}")
endfunction()
sphlua_relative_rpath(sphlua_engine ${CMAKE_INSTALL_LIBDIR})
sphlua_relative_rpath(sphlua_lua ${CMAKE_INSTALL_LIBDIR})
sphlua_relative_rpath(sphlua ${CMAKE_INSTALL_BINDIR})

# Rewrites the usage requirements a target exports: every item the build tree
# uses stays in the build tree ($<BUILD_INTERFACE:...>), except the project's
# own targets (sphlua::lua needs sphlua::engine). A static library's
# dependencies still have to be linked by its host: they are exported link-only
# (sphluaConfig.cmake finds them).
function(sphlua_public_interface target)
  foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_COMPILE_DEFINITIONS INTERFACE_COMPILE_OPTIONS
               INTERFACE_LINK_LIBRARIES)
    get_target_property(items ${target} ${prop})
    if(NOT items)
      continue()
    endif()
    set(rewritten "")
    foreach(item IN LISTS items)
      if(item MATCHES "^\\$<(BUILD_INTERFACE|INSTALL_INTERFACE):" OR item STREQUAL "sphlua_engine")
        list(APPEND rewritten "${item}")
      elseif(prop STREQUAL "INTERFACE_LINK_LIBRARIES" AND NOT BUILD_SHARED_LIBS)
        string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" bare "${item}")
        set(deps ${bare})
        if(TARGET ${bare})  # a usage target of the project (an interface library): what it links
          get_target_property(type ${bare} TYPE)
          get_target_property(imported ${bare} IMPORTED)
          if(type STREQUAL "INTERFACE_LIBRARY" AND NOT imported)
            get_target_property(deps ${bare} INTERFACE_LINK_LIBRARIES)
          endif()
        endif()
        list(APPEND rewritten "$<BUILD_INTERFACE:${item}>")
        foreach(dep IN LISTS deps)
          if(dep)
            list(APPEND rewritten "$<INSTALL_INTERFACE:$<LINK_ONLY:${dep}>>")
          endif()
        endforeach()
      else()
        list(APPEND rewritten "$<BUILD_INTERFACE:${item}>")
      endif()
    endforeach()
    set_property(TARGET ${target} PROPERTY ${prop} "${rewritten}")
  endforeach()
  target_include_directories(${target} INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
endfunction()
sphlua_public_interface(sphlua_engine)
sphlua_public_interface(sphlua_lua)
# The public headers are C++17 (the library is built as C++20).
target_compile_features(sphlua_engine INTERFACE cxx_std_17)

install(TARGETS sphlua_engine sphlua_lua EXPORT sphluaTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS sphlua RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# lib/lua/5.4/: the directory of Lua's default cpath under /usr/local.
if(TARGET sphlua_lua_module)
  sphlua_relative_rpath(sphlua_lua_module ${CMAKE_INSTALL_LIBDIR}/lua/5.4)
  install(TARGETS sphlua_lua_module LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/lua/5.4)
endif()
if(TARGET sphlua_python)
  sphlua_relative_rpath(sphlua_python ${SPHLUA_PYTHON_DIR})
  install(TARGETS sphlua_python LIBRARY DESTINATION ${SPHLUA_PYTHON_DIR})
endif()
foreach(header IN LISTS SPHLUA_PUBLIC_ENGINE_HEADERS)
  get_filename_component(dir ${header} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/engine/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sphlua/${dir})
endforeach()
install(FILES ${SPHLUA_PUBLIC_INCLUDE}/sphlua/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/sphlua)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/lua/include/sphlua DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(SPHLUA_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/sphlua)
install(EXPORT sphluaTargets NAMESPACE sphlua:: DESTINATION ${SPHLUA_CMAKE_DIR})
set(SPHLUA_STATIC_DEPENDENCIES "")
if(NOT BUILD_SHARED_LIBS)
  set(SPHLUA_STATIC_DEPENDENCIES ON)
endif()
set(SPHLUA_CONFIG_OPENMP ${OpenMP_CXX_FOUND})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/sphluaConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/sphluaConfig.cmake INSTALL_DESTINATION ${SPHLUA_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sphluaConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sphluaConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/sphluaConfigVersion.cmake
  DESTINATION ${SPHLUA_CMAKE_DIR})

# pkg-config: relative to the .pc file, so that `cmake --install --prefix P` needs no reconfigure.
if(BUILD_SHARED_LIBS)
  set(SPHLUA_PC_PRIVATE "")
  set(SPHLUA_PC_REQUIRES_PRIVATE "")
else()
  set(SPHLUA_PC_PRIVATE "")
  if(OpenMP_CXX_FOUND)
    set(SPHLUA_PC_PRIVATE "${OpenMP_CXX_FLAGS}")
  endif()
  set(SPHLUA_PC_REQUIRES_PRIVATE "lua5.4 hdf5 fmt")
endif()
file(RELATIVE_PATH SPHLUA_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
configure_file(${CMAKE_CURRENT_LIST_DIR}/sphlua.pc.in ${CMAKE_CURRENT_BINARY_DIR}/sphlua.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sphlua.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
