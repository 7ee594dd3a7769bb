find_package(EXPAT REQUIRED)
icam_test(conform_tests
  SOURCES
    scip_wire_test.cpp
    report_junit_test.cpp
    scip_sensor_suite_test.cpp
    scip_client_suite_test.cpp
    quadlink_suite_test.cpp
    transcript_replay_test.cpp
    cli_test.cpp
    device_server_test.cpp
  LIBS rig_conform rig_sim EXPAT::EXPAT
  LABELS rig conform
  TIMEOUT 300)
# The client suites run the firmware; the CLI test runs benchrig.
add_dependencies(conform_tests icam-host benchrig)
