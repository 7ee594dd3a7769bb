# Tests of target/apps pieces that stand alone (the boards themselves are flown by the rig).
icam_test(target_apps_tests
  SOURCES
    scan_health_test.cpp
    vehicle_health_test.cpp
    blind_brake_test.cpp
    vehicle_yaw_gate_test.cpp
  LIBS icam_target_apps
  LABELS target faults)
