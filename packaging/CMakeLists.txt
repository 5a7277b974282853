# Installation (GNUInstallDirs) and packages (CPack: .deb with dpkg-shlibdeps, .tar.gz).
set(APP_ID org.curvedesigner.CurveDesigner)
install(FILES ${APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${APP_ID}.mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME ${APP_ID}.xml)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/curvedesigner.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps RENAME ${APP_ID}.svg)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/curvedesigner.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/mimetypes RENAME application-x-curve-designer.svg)
foreach(size 16 24 32 48 64 128 256 512)
    install(FILES icons/curvedesigner-${size}.png
            DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps RENAME ${APP_ID}.png)
endforeach()
install(FILES curvedesigner.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/curvedesigner/examples
        FILES_MATCHING PATTERN "*.curves")
# the 100,000-point example (a digitised outline, docs/performance.md): 3 MB, so made by a script
# at build time rather than kept in the repository or compiled into the program
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(LARGE_EXAMPLE ${PROJECT_BINARY_DIR}/examples/large-outline.curves)
add_custom_command(OUTPUT ${LARGE_EXAMPLE}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/examples
    COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/make_large_example.py ${LARGE_EXAMPLE}
    DEPENDS ${PROJECT_SOURCE_DIR}/tools/make_large_example.py
    COMMENT "Making the 100,000-point example project")
add_custom_target(large_example ALL DEPENDS ${LARGE_EXAMPLE})
install(FILES ${LARGE_EXAMPLE} DESTINATION ${CMAKE_INSTALL_DATADIR}/curvedesigner/examples)
if(BUILD_TESTING)  # it loads, solves and exports, as the command line does it
    add_test(NAME large_example_exports
             COMMAND curvedesigner --export ${PROJECT_BINARY_DIR}/examples/large-outline.dxf --dxf-curves curve ${LARGE_EXAMPLE})
endif()
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/file-format.md ${PROJECT_SOURCE_DIR}/docs/engine.md
        ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${PROJECT_SOURCE_DIR}/resources/schema/curve-designer.schema.json DESTINATION ${CMAKE_INSTALL_DATADIR}/curvedesigner)

set(CPACK_PACKAGE_NAME curvedesigner)
set(CPACK_PACKAGE_VENDOR "The Curve Designer developers")
set(CPACK_PACKAGE_CONTACT "Curve Designer developers <developers@curvedesigner.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "CAD-style designer for spline curves")
set(CPACK_PACKAGE_DESCRIPTION "Design spline curves by hand: interpolating polynomials, function and natural
cubic splines, Hermite, Catmull-Rom and cardinal splines, Bezier curves and B-splines, drawn
and exported (SVG, PDF, PNG, DXF) as exact cubic Bezier pieces.")
set(CPACK_PACKAGE_HOMEPAGE_URL "https://curvedesigner.org/")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR "DEB;TGZ")
set(CPACK_PACKAGE_FILE_NAME "${CPACK_PACKAGE_NAME}-${PROJECT_VERSION}-${CMAKE_SYSTEM_PROCESSOR}")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# libqt6svg6 brings the SVG icon plug-in (the toolbar); the recommended packages run the MIME,
# menu and icon triggers
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6svg6")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "shared-mime-info, desktop-file-utils, hicolor-icon-theme")
include(CPack)
