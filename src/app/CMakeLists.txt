# The application: a thin executable over the libraries. The command line lives in curves_cli so
# tests can run it in-process as well as through the real binary.
add_library(curves_cli STATIC cli.cpp)
target_include_directories(curves_cli PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(curves_cli PUBLIC curves::io PRIVATE curves_warnings)
target_compile_definitions(curves_cli PRIVATE QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII)

qt_add_executable(curvedesigner main.cpp)
target_link_libraries(curvedesigner PRIVATE curves_cli curves_warnings)
target_compile_definitions(curvedesigner PRIVATE CURVES_VERSION="${PROJECT_VERSION}")
install(TARGETS curvedesigner RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
