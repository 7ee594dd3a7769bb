# target/control: the nav board's decoupled flight controllers (paper, section 3).
icam_firmware_library(icam_target_control
  derivative_filter.cpp
  pid_axis.cpp
  dead_zone.cpp
  velocity_estimator.cpp
  attitude_mean.cpp
  horizontal_cascade.cpp
  flight_controller.cpp
  param_check.cpp)
