foreach(test
        tst_project_io
        tst_export)
    curves_add_test(${test} SOURCES ${test}.cpp LIBS curves::io Qt6::Gui)
endforeach()
