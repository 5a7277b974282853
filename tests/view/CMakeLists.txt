# The canvas: scene, items and view, painted offscreen and compared pixel by pixel.
curves_add_test(tst_curve_view SOURCES tst_curve_view.cpp LIBS curves::view)
