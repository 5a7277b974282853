# The canvas: scene, items and view. Widgets, no knowledge of the main window.
add_library(curves_view STATIC
    curvature_comb.cpp
    curve_path_item.cpp
    curve_groups.cpp
    curve_scene.cpp
    curve_scene_drag.cpp
    curve_scene_measure.cpp
    curve_scene_transform.cpp
    coordinate_input.cpp
    curve_view.cpp
    drag_backdrop.cpp
    handle_style.cpp
    handles_item.cpp
    joint_marks_item.cpp
    kind_ghosts_item.cpp
    measure_item.cpp
    object_snap.cpp
    snap_mark_item.cpp
    transform_frame_item.cpp
    transform_gesture.cpp
    space_camera.cpp
    space_view.cpp
    space_view_paint.cpp
    view_area.cpp
)
add_library(curves::view ALIAS curves_view)
target_include_directories(curves_view PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(curves_view PUBLIC curves::model Qt6::Widgets PRIVATE curves_warnings)
target_compile_definitions(curves_view PRIVATE QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII)
