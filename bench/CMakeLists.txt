# curvedesigner_bench: Google Benchmark figures for the engine, side by side with GSL's cubic
# splines (a benchmark-only dependency, skipped with a message if absent) and the chapter's
# dense solve. Names are <case>/<impl>/<N>; see docs/performance.md.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
    message(STATUS "Google Benchmark not found (Debian: libbenchmark-dev): curvedesigner_bench is not built")
    return()
endif()
find_package(GSL QUIET)

add_executable(curvedesigner_bench
    bench_main.cpp
    bench_data.cpp
    bench_engine.cpp
    bench_dense.cpp
    bench_fit.cpp
    bench_gsl.cpp
    # the window and files (issue 14)
    bench_app.cpp
    bench_files.cpp
    bench_memory.cpp
    bench_projects.cpp)
target_link_libraries(curvedesigner_bench PRIVATE curves::engine curves::view curves::io curves::startup benchmark::benchmark curves_warnings)
if(GSL_FOUND)
    target_link_libraries(curvedesigner_bench PRIVATE GSL::gsl)
    target_compile_definitions(curvedesigner_bench PRIVATE CURVES_HAVE_GSL=1)
else()
    message(STATUS "GSL not found (Debian: libgsl-dev): the benchmark runs without the gsl comparison")
endif()
set_target_properties(curvedesigner_bench PROPERTIES AUTOUIC OFF AUTORCC OFF)

# our fits against SciPy's FITPACK on the same points: bench/fitpack_compare.py runs it
add_executable(curvedesigner_fit_compare fit_compare.cpp)
target_link_libraries(curvedesigner_fit_compare PRIVATE curves::engine curves_warnings)
set_target_properties(curvedesigner_fit_compare PROPERTIES AUTOMOC OFF AUTOUIC OFF AUTORCC OFF)

if(BUILD_TESTING)
    # a smoke run, so the benchmark cannot rot: every case at its smallest size, briefly
    add_test(NAME curvedesigner_bench_smoke
             COMMAND curvedesigner_bench --benchmark_filter=/100$ --benchmark_min_time=0.001)
    add_test(NAME curvedesigner_bench_app_smoke
             COMMAND curvedesigner_bench "--benchmark_filter=^(drag_step|paint_fit|open|open_curves|import_curves|save|export_svg|export_dxf|export_pdf|sample_csv)/(.*/)?1000$"
                     --benchmark_min_time=0.001)
    set_tests_properties(curvedesigner_bench_smoke curvedesigner_bench_app_smoke PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=offscreen)
endif()
