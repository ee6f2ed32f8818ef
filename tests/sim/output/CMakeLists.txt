smartobj_test(sim_output_tests
  SOURCES event_log_test.cpp file_writer_test.cpp events_doc_test.cpp
  LIBS smartobj::sim_cosim ZLIB::ZLIB)
