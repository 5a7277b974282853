# libFuzzer targets (clang only: the "fuzz" preset). Each links -fsanitize=fuzzer; the libraries
# it tests are built with -fsanitize=fuzzer-no-link,address,undefined by the preset.
add_executable(fuzz_project_loader fuzz_project_loader.cpp)
target_link_libraries(fuzz_project_loader PRIVATE curves::io curves_warnings)
target_link_options(fuzz_project_loader PRIVATE -fsanitize=fuzzer)
