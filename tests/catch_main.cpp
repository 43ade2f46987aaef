// Catch2's runner, compiled once for both test executables (unit_tests and
// lua_tests): with CATCH_CONFIG_MAIN the header expands to the whole
// framework, the slowest unit of the test build.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
