# libFuzzer targets (clang only: the "fuzz" preset). Each links -fsanitize=fuzzer; the libraries
# it tests are built with -fsanitize=fuzzer-no-link,address,undefined by the preset.
foreach(target fuzz_project_loader fuzz_svg_reader fuzz_dxf_reader fuzz_point_text)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE curves::io curves_warnings)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
