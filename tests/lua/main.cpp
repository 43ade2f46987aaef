// Catch2 main for the Lua-layer tests (lua_tests).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
