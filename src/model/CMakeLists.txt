# The document model: value types, the Document with its undo stack, commands, the Editor,
# selection and the Qt item models the panels show. Qt Gui (QUndoStack lives there in Qt 6),
# no Widgets.
add_library(curves_model STATIC
    document.cpp
    drawing_bounds.cpp
    editor.cpp
    editor_points.cpp
    editor_properties.cpp
    editor_shapes.cpp
    kind_names.cpp
    point_drag.cpp
    project.cpp
    curve_list_model.cpp
    curve_status.cpp
    point_table_model.cpp
    selection.cpp
    commands/add_curve_command.cpp
    commands/insert_points_command.cpp
    commands/move_curve_command.cpp
    commands/move_points_command.cpp
    commands/remove_curve_command.cpp
    commands/remove_points_command.cpp
    commands/set_properties_command.cpp
    commands/set_spec_command.cpp
)
add_library(curves::model ALIAS curves_model)
target_include_directories(curves_model PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(curves_model PUBLIC curves::engine Qt6::Gui PRIVATE curves_warnings)
target_compile_definitions(curves_model PRIVATE QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII)
