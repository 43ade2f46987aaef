# The installed package as a host sees it: install into a temporary prefix,
# then build and run the examples against that prefix only (CMake package,
# pkg-config, the Lua module from lua5.4, the Python module from Debian's
# python3), and compile every installed header alone with -Wall -Wextra -Werror.
find_program(SPHLUA_LUA_INTERPRETER lua5.4)
if(NOT SPHLUA_LUA_INTERPRETER)
  set(SPHLUA_LUA_INTERPRETER lua5.4)  # missing: the test fails and says so
endif()
add_test(NAME "install: package, headers alone, examples in C++, Lua and Python"
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_BINARY_DIR}/install_test -DCXX=${CMAKE_CXX_COMPILER}
    -DLUA=${SPHLUA_LUA_INTERPRETER} -DPYTHON=${SPHLUA_SYSTEM_PYTHON}
    -DPYTHON_DIR=${SPHLUA_PYTHON_DIR} -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
    -P ${CMAKE_CURRENT_LIST_DIR}/check_install.cmake)
set_tests_properties("install: package, headers alone, examples in C++, Lua and Python" PROPERTIES TIMEOUT 240)
