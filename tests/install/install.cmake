# The installed package as a host sees it: install into a temporary prefix,
# compile every installed header alone with -Wall -Wextra -Werror against that
# prefix only (CMake package, pkg-config), and run the installed executable.
add_test(NAME "install: package, headers alone, the installed executable"
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_BINARY_DIR}/install_test -DCXX=${CMAKE_CXX_COMPILER}
    -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
    -P ${CMAKE_CURRENT_LIST_DIR}/check_install.cmake)
set_tests_properties("install: package, headers alone, the installed executable" PROPERTIES TIMEOUT 240)
