cmake_minimum_required(VERSION 3.25)
project(CurveDesigner VERSION 0.1.0
        DESCRIPTION "CAD-style curve designer: splines you can shape by hand"
        HOMEPAGE_URL "https://example.invalid/curve-designer"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(CURVES_BUILD_BENCH "Build the curvedesigner_bench benchmarks (needs Google Benchmark)" ON)
option(CURVES_BUILD_FUZZ "Build the libFuzzer targets (clang; the fuzz preset)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets PrintSupport Svg Test)
qt_standard_project_setup()   # AUTOMOC, AUTOUIC and GNUInstallDirs
set(CMAKE_AUTORCC ON)

# Warnings for every target of ours, as an INTERFACE library so nothing is directory-scoped.
add_library(curves_warnings INTERFACE)
target_compile_options(curves_warnings INTERFACE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor>)

include(CTest)
add_subdirectory(src)
if(BUILD_TESTING)
    add_subdirectory(tests)
endif()
if(CURVES_BUILD_BENCH)
    add_subdirectory(bench)
endif()
if(CURVES_BUILD_FUZZ)
    add_subdirectory(tests/fuzz)
endif()
add_subdirectory(packaging)
