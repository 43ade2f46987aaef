# cmake -P: the steps of the install test (install.cmake says what it shows).
# Each step stops the test with the command's output when it fails.
cmake_minimum_required(VERSION 3.20)
set(PREFIX ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(step what)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: ${what} failed (${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "install test: ${what}: ok")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

function(expect what text)
  string(FIND "${step_output}" "${text}" at)
  if(at LESS 0)
    message(FATAL_ERROR "install test: ${what}: expected '${text}' in:\n${step_output}")
  endif()
endfunction()

step("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX})

# What is installed, and what is not: no internal header.
foreach(f ${LIBDIR}/cmake/sphlua/sphluaConfig.cmake ${LIBDIR}/pkgconfig/sphlua.pc include/sphlua/deck.hpp
          include/sphlua/api/simulation.hpp include/sphlua/version.hpp bin/sphlua ${LIBDIR}/lua/5.4/sphlua.so)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "install test: ${f} is not installed")
  endif()
endforeach()
file(GLOB_RECURSE installed_headers ${PREFIX}/include/*)
foreach(h IN LISTS installed_headers)
  file(STRINGS ${h} includes REGEX "^#include")
  foreach(line IN LISTS includes)
    # the standard library, another public header, or a file next to it: nothing else
    if(NOT line MATCHES "^#include (<[a-z_]+>|<sphlua/[a-z_/]+\\.hpp>|\"[a-z_./]+\\.hpp\")")
      message(FATAL_ERROR "install test: ${h} includes what a host may not have: ${line}")
    endif()
  endforeach()
endforeach()
file(GLOB_RECURSE internal ${PREFIX}/include/*engine_impl* ${PREFIX}/include/*pass.hpp ${PREFIX}/include/*particles*)
if(internal)
  message(FATAL_ERROR "install test: internal headers installed: ${internal}")
endif()

# The executable finds its libraries from the prefix (no LD_LIBRARY_PATH).
step("installed sphlua --version" ${PREFIX}/bin/sphlua --version)
expect("installed sphlua --version" "sphlua ")
step("installed sphlua, a dry run" ${PREFIX}/bin/sphlua decks/rods.lua n=20 --dry-run)

# Every installed header alone, -Werror.
step("configure the header check" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/headers -B ${WORK_DIR}/headers
     -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_CXX_COMPILER=${CXX} -DSPHLUA_INCLUDE_DIR=${PREFIX}/include)
step("every installed header alone, -Wall -Wextra -Werror" ${CMAKE_COMMAND} --build ${WORK_DIR}/headers -j2)

# The C++ examples with find_package(sphlua) from the prefix.
step("configure examples/ with find_package(sphlua)" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples -B ${WORK_DIR}/examples
     -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_CXX_COMPILER=${CXX})
step("build the examples" ${CMAKE_COMMAND} --build ${WORK_DIR}/examples -j2)
step("examples: rods_sweep, 20 runs in process" ${WORK_DIR}/examples/rods_sweep decks/rods.lua n=40)
expect("rods_sweep" "20 runs in process")
step("examples: a scene in C++ without Lua" ${WORK_DIR}/examples/scene)
expect("scene" "ke_recovery")

# pkg-config: a host built from its flags alone.
set(ENV{PKG_CONFIG_PATH} ${PREFIX}/${LIBDIR}/pkgconfig)
step("pkg-config --cflags --libs sphlua" pkg-config --cflags --libs sphlua)
string(STRIP "${step_output}" pc_flags)
separate_arguments(pc_flags UNIX_COMMAND "${pc_flags}")
step("build the scene example with pkg-config's flags" ${CXX} -std=c++17 ${SOURCE_DIR}/examples/cpp/scene.cpp
     ${pc_flags} -Wl,-rpath,${PREFIX}/${LIBDIR} -o ${WORK_DIR}/scene_pc)
step("run it" ${WORK_DIR}/scene_pc)

# Stock lua5.4: require "sphlua" from the prefix's module, and a deck run as a plain Lua script.
set(ENV{LUA_CPATH} "${PREFIX}/${LIBDIR}/lua/5.4/?.so;;")
step("examples: the Lua sweep in lua5.4" ${LUA} examples/lua/sweep.lua decks/rods.lua n=40)
expect("lua sweep" "a typo is caught: decks/rods.lua:")
step("a deck as a plain script of lua5.4" ${LUA} -l sph=sphlua -e "sph.configure{ args = arg }"
     decks/rods.lua n=40 v0=5)

# Debian's python3: import sphlua from the prefix.
set(ENV{PYTHONPATH} ${PREFIX}/${PYTHON_DIR})
step("examples: the Python sweep" ${PYTHON} examples/python/sweep.py decks/rods.lua n=40)
expect("python sweep" "a typo is caught: decks/rods.lua:")
