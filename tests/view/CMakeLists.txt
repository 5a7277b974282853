# The canvas (mirrors src/view): the view painted offscreen and compared pixel by pixel, the curve
# items' exact observation, the comb's sampling, the handles, and the scene's gestures.
foreach(test
        tst_curve_view
        tst_curve_path_item
        tst_curvature_comb
        tst_handles_item
        tst_curve_scene
        tst_curve_groups
        tst_drag_backdrop
        tst_space_camera
        tst_coordinate_input
        tst_object_snap)
    curves_add_test(${test} SOURCES ${test}.cpp LIBS curves::view)
endforeach()
