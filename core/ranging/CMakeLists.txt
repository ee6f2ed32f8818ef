# Ranging: RSSI -> dBm -> range by the path-loss model of PAPER.md eq. (1), the calibration table, and the range sensor models.
smartobj_module(core_ranging SOURCES path_loss.cpp calibration_table.cpp wall_loss_model.cpp range_sensor_model.cpp PUBLIC_LIBS smartobj::core_common Eigen3::Eigen)
