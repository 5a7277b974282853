# The application's tests: the command line through the real binary.
curves_add_test(tst_cli SOURCES tst_cli.cpp LIBS curves::io Qt6::Gui)
add_library(fail_fdatasync SHARED fail_fdatasync.cpp)  # preloaded: a disk whose syncs fail
target_compile_definitions(tst_cli PRIVATE
    FAIL_FDATASYNC_LIBRARY="$<TARGET_FILE:fail_fdatasync>"
    CURVEDESIGNER_EXE="$<TARGET_FILE:curvedesigner>"
    CURVES_VERSION="${PROJECT_VERSION}")
add_dependencies(tst_cli curvedesigner fail_fdatasync)

# The window, driven through its widgets offscreen.
curves_add_test(tst_main_window SOURCES tst_main_window.cpp LIBS curves::app)
curves_add_test(tst_window_consistency SOURCES tst_window_consistency.cpp LIBS curves::app)

# Autosave and recovery: a real window process killed after an autosave, then recovered.
add_executable(autosave_worker autosave_worker.cpp)
target_link_libraries(autosave_worker PRIVATE curves::app curves_warnings)
curves_add_test(tst_autosave SOURCES tst_autosave.cpp LIBS curves::app)
target_compile_definitions(tst_autosave PRIVATE AUTOSAVE_WORKER="$<TARGET_FILE:autosave_worker>")
add_dependencies(tst_autosave autosave_worker)
curves_add_test(tst_progress SOURCES tst_progress.cpp LIBS curves::app)
curves_add_test(tst_view_planes SOURCES tst_view_planes.cpp LIBS curves::app)
curves_add_test(tst_four_views SOURCES tst_four_views.cpp LIBS curves::app)
curves_add_test(tst_judging SOURCES tst_judging.cpp LIBS curves::app)
curves_add_test(tst_shapes SOURCES tst_shapes.cpp LIBS curves::app)
curves_add_test(tst_import SOURCES tst_import.cpp LIBS curves::app)

# The heap's huge pages: a probe that starts as the program does.
add_executable(huge_page_probe huge_page_probe.cpp)
target_link_libraries(huge_page_probe PRIVATE curves::startup curves_warnings)
set_target_properties(huge_page_probe PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)
curves_add_test(tst_huge_page_heap SOURCES tst_huge_page_heap.cpp LIBS curves::startup Qt6::Core)
target_compile_definitions(tst_huge_page_heap PRIVATE HUGE_PAGE_PROBE="$<TARGET_FILE:huge_page_probe>")
add_dependencies(tst_huge_page_heap huge_page_probe)
