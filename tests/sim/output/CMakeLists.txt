smartobj_test(sim_output_tests
  SOURCES map_layout_test.cpp map_picture_test.cpp picture_text_test.cpp event_log_test.cpp file_writer_test.cpp
          events_doc_test.cpp run_headline_test.cpp picture_encoding_test.cpp
  LIBS smartobj::sim_output smartobj::sim_cosim ZLIB::ZLIB)
