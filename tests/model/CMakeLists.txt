foreach(test
        tst_commands
        tst_point_drag
        tst_random_edits
        tst_item_models
        tst_selection)
    curves_add_test(${test} SOURCES ${test}.cpp LIBS curves::model)
endforeach()
