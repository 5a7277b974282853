foreach(test
        tst_project_io
        tst_project_fast_reader
        tst_point_text
        tst_svg_path
        tst_dxf_import
        tst_dxf_librecad
        tst_export)
    curves_add_test(${test} SOURCES ${test}.cpp LIBS curves::io Qt6::Gui)
endforeach()
curves_add_test(tst_svg_import SOURCES tst_svg_import.cpp LIBS curves::io Qt6::Gui Qt6::Svg)

# SIGKILL during saves: a real subprocess saving over and over
add_executable(save_worker save_worker.cpp)
target_link_libraries(save_worker PRIVATE curves::io curves_warnings)
curves_add_test(tst_save_kill SOURCES tst_save_kill.cpp LIBS curves::io)
target_compile_definitions(tst_save_kill PRIVATE SAVE_WORKER="$<TARGET_FILE:save_worker>")
add_dependencies(tst_save_kill save_worker)
