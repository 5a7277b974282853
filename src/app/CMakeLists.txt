# The application: the command line (curves_cli), the window and its panels (curves_app), and a
# thin executable. The libraries let tests run the command line in-process and drive the window.
# Started before anything else by the executable and the benchmarks: plain C++, no Qt.
add_library(curves_startup STATIC huge_page_heap.cpp)
add_library(curves::startup ALIAS curves_startup)
target_include_directories(curves_startup PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(curves_startup PRIVATE curves_warnings)
set_target_properties(curves_startup PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)

add_library(curves_cli STATIC cli.cpp)
add_library(curves::cli ALIAS curves_cli)
target_include_directories(curves_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(curves_cli PUBLIC curves::io PRIVATE curves_warnings)
target_compile_definitions(curves_cli PRIVATE QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII)

add_library(curves_app STATIC
    autosaver.cpp
    background_work.cpp
    dialogs.cpp
    export_dialog.cpp
    fit_dialog.cpp
    main_window.cpp
    main_window_files.cpp
    main_window_import.cpp
    main_window_menus.cpp
    main_window_views.cpp
    main_window_recovery.cpp
    main_window_shapes.cpp
    preferences_dialog.cpp
    print_drawing.cpp
    project_loading.cpp
    recovery_dialog.cpp
    shortcuts.cpp
    transform_dialog.cpp
    import_points_dialog.cpp
    import_report_dialog.cpp
    panels/curvature_panel.cpp
    panels/curves_panel.cpp
    panels/equations_panel.cpp
    panels/points_panel.cpp
    panels/properties_panel.cpp
    ${PROJECT_SOURCE_DIR}/resources/curvedesigner.qrc
)
add_library(curves::app ALIAS curves_app)
set_target_properties(curves_app PROPERTIES AUTOUIC_SEARCH_PATHS ${PROJECT_SOURCE_DIR}/ui)
target_include_directories(curves_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(curves_app PUBLIC curves::view curves::io Qt6::Widgets Qt6::PrintSupport PRIVATE curves_warnings)
target_compile_definitions(curves_app PRIVATE QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII
    CURVES_EXAMPLES_SOURCE_DIR="${PROJECT_SOURCE_DIR}/resources/examples")

qt_add_executable(curvedesigner main.cpp)
target_link_libraries(curvedesigner PRIVATE curves::startup curves::cli curves::app curves_warnings)
target_compile_definitions(curvedesigner PRIVATE CURVES_VERSION="${PROJECT_VERSION}")
install(TARGETS curvedesigner RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
