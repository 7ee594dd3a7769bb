# The Hokuyo twin (UTM-30LX, URG-04LX) on the sensor-side SCIP codec.
icam_rig_library(rig_devices_hokuyo
  hokuyo_model.cpp
  measurement.cpp
  uart_garbler.cpp
  analytic_room.cpp
  hokuyo_device.cpp
  hokuyo_commands.cpp
  hokuyo_replies.cpp)
target_link_libraries(rig_devices_hokuyo PUBLIC icam_protocol_scip)

# The rig's world (rig/world's ray caster) as the twin's RangeSource: kept apart so that the
# twin itself does not depend on rig/world.
icam_rig_library(rig_devices_hokuyo_world world_range_source.cpp)
target_link_libraries(rig_devices_hokuyo_world PUBLIC rig_devices_hokuyo rig_world)
