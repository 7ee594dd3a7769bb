# rig/replay: real CARMEN laser logs through the firmware's SLAM core, offline, scored against
# the ground-truth relations of Kümmerle et al. (2009). zlib reads the gzip logs.
find_package(ZLIB REQUIRED)
icam_rig_library(rig_replay
  carmen_log.cpp
  gz_file.cpp
  relations.cpp
  kuemmerle_score.cpp
  reference_path.cpp
  replay.cpp
  replay_outputs.cpp
  scip_step_map.cpp
)
target_link_libraries(rig_replay PUBLIC icam_target_slam icam_target_heading rig_report rig_devices_hokuyo
  nlohmann_json::nlohmann_json ZLIB::ZLIB)

# --through-wire: the logged scans served by the Hokuyo twin over SCIP to icam-host in
# lockstep (rig/sim's wires, child process and lockstep master).
icam_rig_library(rig_replay_wire log_scan_server.cpp through_wire.cpp)
target_link_libraries(rig_replay_wire PUBLIC rig_replay rig_sim)
