foreach(test
        tst_project_io)
    curves_add_test(${test} SOURCES ${test}.cpp LIBS curves::io)
endforeach()
