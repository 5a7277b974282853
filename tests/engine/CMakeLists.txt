foreach(test
        tst_engine_is_qt_free
        tst_chapter_examples)
    curves_add_test(${test} SOURCES ${test}.cpp LIBS curves::engine)
endforeach()
