smartobj_test(sim_output_tests SOURCES map_layout_test.cpp map_picture_test.cpp picture_text_test.cpp LIBS smartobj::sim_output)
