# One app per board: each a step(now) loop over its HAL, the same code on a board and on the
# host (target/ports/host/icam-host runs both).
icam_firmware_library(icam_target_apps slam_board.cpp nav_board.cpp scan_health.cpp vehicle_yaw_gate.cpp vehicle_health.cpp blind_brake.cpp)
target_link_libraries(icam_target_apps PUBLIC
  icam_target_driver_scip icam_target_heading icam_target_slam icam_target_nav
  icam_target_control icam_target_driver_quadlink icam_target_driver_telemetry icam_target_driver_framed_port icam_protocol_boardlink icam_protocol_telemetry icam_protocol_quadlink
  icam_protocol_framing icam_hal)
