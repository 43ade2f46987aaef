# import sphlua (sphlua_python.cpp): pybind11 and numpy from Debian
# (python3-pybind11, python3-numpy; tools/bootstrap.sh). Debian's python3 is
# the one they belong to, whatever else is first on PATH.
if(NOT BUILD_SHARED_LIBS)
  message(STATUS "sphlua: no Python module in a static build (its libraries are not position-independent)")
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the sphlua module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "sphlua: the Python module needs Python 3 and pybind11 (tools/bootstrap.sh installs them); "
                      "configure with -DSPHLUA_PYTHON=OFF to build without it")
endif()
# NO_EXTRAS: no link-time optimisation (minutes of build for a thin wrapper).
pybind11_add_module(sphlua_python MODULE NO_EXTRAS sphlua_python.cpp)
target_link_libraries(sphlua_python PRIVATE sphlua_lua)
sphlua_optimise_lightly(sphlua_python)
set_target_properties(sphlua_python PROPERTIES OUTPUT_NAME sphlua LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
# Where `cmake --install` puts it, under the prefix (PYTHONPATH=<prefix>/<this>;
# Debian's python3 reads /usr/local/lib/python3.N/dist-packages by itself).
if(Python3_SITEARCH MATCHES "dist-packages")
  set(site dist-packages)
else()
  set(site site-packages)
endif()
set(SPHLUA_PYTHON_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${site}
  CACHE STRING "Install directory of the Python module, relative to the prefix")
