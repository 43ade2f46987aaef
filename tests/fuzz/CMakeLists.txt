# libFuzzer targets (SPHLUA_FUZZ=ON, clang). How to run them: docs/testing.md, "Sanitizers and fuzzing".
add_executable(fuzz_deck fuzz_deck.cpp)
target_link_libraries(fuzz_deck PRIVATE sphlua_lua)
target_link_options(fuzz_deck PRIVATE -fsanitize=fuzzer)
set_target_properties(fuzz_deck PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
