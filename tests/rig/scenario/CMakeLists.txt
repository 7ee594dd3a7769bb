icam_test(rig_scenario_test
  SOURCES
    fixtures_test.cpp
    malformed_test.cpp
    world_test.cpp
    world_file_test.cpp
  LIBS rig_scenario rig_report
  LABELS rig)
