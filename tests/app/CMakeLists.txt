# The application's tests: the command line through the real binary.
curves_add_test(tst_cli SOURCES tst_cli.cpp LIBS curves::io Qt6::Gui)
target_compile_definitions(tst_cli PRIVATE
    CURVEDESIGNER_EXE="$<TARGET_FILE:curvedesigner>"
    CURVES_VERSION="${PROJECT_VERSION}")
add_dependencies(tst_cli curvedesigner)

# The window, driven through its widgets offscreen.
curves_add_test(tst_main_window SOURCES tst_main_window.cpp LIBS curves::app)
curves_add_test(tst_window_consistency SOURCES tst_window_consistency.cpp LIBS curves::app)
