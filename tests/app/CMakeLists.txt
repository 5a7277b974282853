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
