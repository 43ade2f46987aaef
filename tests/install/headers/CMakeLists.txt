# Every installed header of sphlua compiled alone, in a translation unit of
# its own, by a host that has nothing but the installed package:
# -Wall -Wextra -Wpedantic -Werror, and the standard the package asks for.
cmake_minimum_required(VERSION 3.20)
project(sphlua_headers LANGUAGES CXX)
find_package(sphlua REQUIRED)

file(GLOB_RECURSE headers RELATIVE ${SPHLUA_INCLUDE_DIR} ${SPHLUA_INCLUDE_DIR}/sphlua/*.hpp)
if(NOT headers)
  message(FATAL_ERROR "no headers under ${SPHLUA_INCLUDE_DIR}/sphlua")
endif()
set(sources "")
foreach(h IN LISTS headers)
  string(MAKE_C_IDENTIFIER ${h} stem)
  set(tu ${CMAKE_CURRENT_BINARY_DIR}/${stem}.cpp)
  file(WRITE ${tu} "#include <${h}>\n#include <${h}>  // twice: the include guard holds\n")
  list(APPEND sources ${tu})
endforeach()
add_library(headers_alone OBJECT ${sources})
target_link_libraries(headers_alone PRIVATE sphlua::lua)
target_compile_options(headers_alone PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror)
# -I, not -isystem: warnings in system headers are not reported, and these are the ones checked.
set_target_properties(headers_alone PROPERTIES NO_SYSTEM_FROM_IMPORTED ON)
