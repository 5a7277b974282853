foreach(test
        tst_engine_is_qt_free
        tst_layering
        tst_chapter_examples
        tst_kind_properties
        tst_validation
        tst_golden
        tst_tridiagonal
        tst_bspline
        tst_analysis
        tst_curve_measures
        tst_local_rebuild
        tst_polynomial
        tst_sampling
        tst_view_orientation
        tst_continuity)
    curves_add_test(${test} SOURCES ${test}.cpp LIBS curves::engine)
endforeach()
