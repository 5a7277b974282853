# Qt Test executables through CTest, headless. Tests mirror src/: engine/, model/, io/, view/, app/.
function(curves_add_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} Qt6::Test curves_warnings)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
    target_compile_definitions(${name} PRIVATE
        CURVES_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        CURVES_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

add_subdirectory(engine)
add_subdirectory(model)
add_subdirectory(io)
add_subdirectory(view)
add_subdirectory(app)
