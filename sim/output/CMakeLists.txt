# Run outputs (written through core/io): the JSON Lines event log (plain or gzip, zlib), the map picture and the
# text fitting it shares with the camera pictures, the one-line summary `smartobj run` prints.
smartobj_module(sim_output
  SOURCES event_log.cpp file_writer.cpp map_layout.cpp map_legend.cpp map_picture.cpp picture_encoding.cpp picture_text.cpp run_headline.cpp trajectory_errors_json.cpp write_run.cpp
  PUBLIC_LIBS smartobj::core_io smartobj::sim_scenario nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs
  PRIVATE_LIBS ZLIB::ZLIB)
