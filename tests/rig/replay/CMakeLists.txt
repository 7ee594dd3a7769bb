# Tests of rig/replay: the CARMEN and relations readers on hand-written lines, the Kümmerle
# scoring on hand-made poses with answers worked out on paper, and the real ACES log replayed
# and scored (a regression guard on the measured error). All read or need the shared datasets
# or exercise the dataset path: label `datasets`.
icam_test(rig_replay_test
  SOURCES
    carmen_log_test.cpp
    relations_test.cpp
    kuemmerle_score_test.cpp
    reference_path_test.cpp
    replay_test.cpp
  LIBS rig_replay
  LABELS datasets
  TIMEOUT 170)

# --through-wire's pieces, fast and without the datasets: the SICK -> SCIP step map on
# hand-worked vectors, the logged scans as the twin's world, icam-host's --param.
icam_test(rig_replay_wire_unit_test
  SOURCES
    scip_step_map_test.cpp
    log_scan_server_test.cpp
    wire_params_test.cpp
  LIBS rig_replay_wire icam_port_host
  LABELS rig)

# ACES through the wire: benchrig replay --through-wire spawning icam-host (about 20 s on an
# idle 2-core machine), a regression guard on what it measured (rig/replay/README.md).
find_package(nlohmann_json REQUIRED)
icam_test(rig_replay_wire_test SOURCES through_wire_test.cpp LIBS nlohmann_json::nlohmann_json LABELS datasets TIMEOUT 240)
add_dependencies(rig_replay_wire_test benchrig icam-host)

# A robot standing in a room made here, through the Hokuyo twin and icam-host (a second or two).
icam_test(rig_replay_wire_room_test SOURCES through_wire_room_test.cpp LIBS rig_replay_wire LABELS rig)
add_dependencies(rig_replay_wire_room_test icam-host)
