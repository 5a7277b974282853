# File formats: the project file (read, write, atomic save), CSV sampling and exporters.
add_library(curves_io STATIC
    chunked_text.cpp
    drawing.cpp
    dxf_collector.cpp
    dxf_reader.cpp
    dxf_writer.cpp
    exporter.cpp
    import_report.cpp
    number_text.cpp
    json_syntax_error.cpp
    painted_drawing.cpp
    pdf_writer.cpp
    point_text.cpp
    project_fast_reader.cpp
    project_file.cpp
    project_reader.cpp
    project_writer.cpp
    recovery_store.cpp
    sample_csv.cpp
    svg_path.cpp
    svg_reader.cpp
    svg_shapes.cpp
    svg_values.cpp
    svg_writer.cpp
)
add_library(curves::io ALIAS curves_io)
target_include_directories(curves_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
find_package(PkgConfig REQUIRED)
pkg_check_modules(DXFLIB REQUIRED IMPORTED_TARGET dxflib)  # Debian: libdxflib-dev
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)  # Debian: libdeflate-dev; the PDF writer's compression
target_link_libraries(curves_io PUBLIC curves::model PRIVATE PkgConfig::DXFLIB PkgConfig::LIBDEFLATE curves_warnings)
target_compile_definitions(curves_io PRIVATE QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII)
