# rig/faults: the fault plan (scheduling, seeded injection on each wire and direction,
# Hokuyo and AR100B faults) that `benchrig run` builds from a scenario's `faults:` list.
icam_rig_library(rig_faults
  wire_faults.cpp
  fault_plan.cpp)
target_link_libraries(rig_faults PUBLIC
  rig_scenario rig_devices_hokuyo rig_devices_ar100b rig_world rig_physics nlohmann_json::nlohmann_json)
