# rig/sim: the mission loop. Wires (link + device + pacing + capture), lockstep with the
# firmware, the run record, and `benchrig run`.
icam_rig_library(rig_sim
  child_process.cpp
  run_record.cpp
  wire.cpp
  lockstep_master.cpp
  vehicle_overrides.cpp
  port_plan.cpp
  latency_summary.cpp
  laser_model.cpp
  mission.cpp)
target_link_libraries(rig_sim PUBLIC
  rig_faults rig_transport rig_devices_hokuyo rig_devices_hokuyo_world rig_devices_ar100b rig_devices_ground_station rig_physics
  rig_world rig_scenario rig_report icam_protocol_lockstep nlohmann_json::nlohmann_json)
