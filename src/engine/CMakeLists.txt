# The spline engine: plain C++20 over Eigen, no Qt (a test and the check below enforce it).
add_library(curves_engine STATIC
    affine_map.cpp
    bezier.cpp
    bezier_nodes.cpp
    analysis.cpp
    bounds.cpp
    bspline.cpp
    chapter_system.cpp
    chapter_system_graph.cpp
    chapter_system_hobby.cpp
    chapter_system_spline.cpp
    continuity.cpp
    conversion.cpp
    curve_kind.cpp
    curvature_profile.cpp
    curve_measures.cpp
    curve_spec.cpp
    elliptic_arc.cpp
    fit_bezier.cpp
    fit_bspline.cpp
    flatten.cpp
    global_spline.cpp
    global_window.cpp
    hobby.cpp
    kind_comparison.cpp
    knots.cpp
    local_spline.cpp
    nearest_point.cpp
    nurbs.cpp
    piece_source.cpp
    piecewise_curve.cpp
    polynomial.cpp
    polynomial_pieces.cpp
    spec_error.cpp
    split_join.cpp
    validate.cpp
    view_orientation.cpp
)
add_library(curves::engine ALIAS curves_engine)
target_include_directories(curves_engine PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(curves_engine PUBLIC Eigen3::Eigen PRIVATE curves_warnings)
target_compile_options(curves_engine PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wconversion -Wsign-conversion>)
set_target_properties(curves_engine PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)

# The engine links Eigen and nothing else.
get_target_property(_engine_links curves_engine LINK_LIBRARIES)
foreach(_lib IN LISTS _engine_links)
    if(NOT _lib MATCHES "^(Eigen3::Eigen|\\$<LINK_ONLY:curves_warnings>|curves_warnings)$")
        message(FATAL_ERROR "curves_engine must link only Eigen, but links ${_lib}")
    endif()
endforeach()
