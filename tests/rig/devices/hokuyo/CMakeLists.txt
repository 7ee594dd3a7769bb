icam_test(hokuyo_device_tests
  SOURCES
    hokuyo_commands_test.cpp
    hokuyo_stream_test.cpp
    hokuyo_modes_test.cpp
    hokuyo_measurement_test.cpp
    hokuyo_faults_test.cpp
    hokuyo_connect_test.cpp
  LIBS rig_devices_hokuyo
  LABELS rig)

# The rig's world as the twin's RangeSource (rig_devices_hokuyo_world).
icam_test(hokuyo_world_source_test
  SOURCES world_range_source_test.cpp
  LIBS rig_devices_hokuyo_world
  LABELS rig)
