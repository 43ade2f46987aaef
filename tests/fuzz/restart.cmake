# libFuzzer target for the restart reader (SPHLUA_FUZZ=ON, clang; not in CI).
# How to run it: docs/testing.md, "Fuzzing the restart reader".
add_executable(fuzz_restart ${CMAKE_CURRENT_LIST_DIR}/fuzz_restart.cpp)
target_link_libraries(fuzz_restart PRIVATE sphlua_engine)
target_compile_options(fuzz_restart PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_restart PRIVATE -fsanitize=fuzzer,address,undefined)
set_target_properties(fuzz_restart PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
