# target/slam: the orthogonal line SLAM (paper, section 4), one file a step.
icam_firmware_library(icam_target_slam
  preprocess.cpp
  clustering.cpp
  line_fit.cpp
  split_merge.cpp
  wall_ends.cpp
  orthogonal_fit.cpp
  motion_estimate.cpp
  line_map.cpp
  see_through.cpp
  keyframes.cpp
  loop_closure.cpp
  ortho_slam.cpp
  scan_translation.cpp
  scan_icp.cpp
  param_check.cpp)
target_link_libraries(icam_target_slam PUBLIC icam_protocol_common icam_target_control)
