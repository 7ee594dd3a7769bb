# target/heading: the yaw from the scan's angular histogram (paper, section 3).
icam_firmware_library(icam_target_heading
  surface_direction.cpp
  wall_runs.cpp
  folded_histogram.cpp
  scan_rotation.cpp
  heading_estimator.cpp
  param_check.cpp)
target_link_libraries(icam_target_heading PUBLIC icam_protocol_common icam_target_control)
