# The fault plan (rig/faults) and the fault scenarios (label `faults`).
icam_test(rig_faults_test
  SOURCES wire_faults_test.cpp world_faults_test.cpp
  LIBS rig_faults
  LABELS faults rig)

# A fault mission: benchrig runs the scenario (exit 0 only when every pass criterion holds),
# then fault_mission checks report.json: every fault started, injected something, and (with
# --recover-max-s) each laser fault's stream came back within that bound.
find_package(nlohmann_json REQUIRED)
add_executable(fault_mission fault_mission.cpp)
set_target_properties(fault_mission PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON)
target_link_libraries(fault_mission PRIVATE nlohmann_json::nlohmann_json)
set(fault_scenarios ${PROJECT_SOURCE_DIR}/fixtures/scenarios)
# EXPECT: checks of report.json numbers (fault_mission --expect), e.g. what the twin counted
# or what the firmware's FaultCounters telemetry says it detected.
function(icam_fault_mission name)
  cmake_parse_arguments(F "" "RECOVER_MAX_S;TIMEOUT" "EXPECT" ${ARGN})
  set(args --benchrig $<TARGET_FILE:benchrig> --scenario ${fault_scenarios}/${name}.yaml
      --out ${CMAKE_BINARY_DIR}/fault_runs/${name})
  if(F_RECOVER_MAX_S)
    list(APPEND args --recover-max-s ${F_RECOVER_MAX_S})
  endif()
  foreach(e ${F_EXPECT})
    list(APPEND args --expect ${e})
  endforeach()
  if(NOT F_TIMEOUT)
    set(F_TIMEOUT 900)
  endif()
  add_test(NAME faults.${name} COMMAND fault_mission ${args})
  set_tests_properties(faults.${name} PROPERTIES LABELS "faults;mission" TIMEOUT ${F_TIMEOUT})
endfunction()
# faults_exp1_byte_errors (1e-3 on every wire) is flown by hand for now: the vehicle and
# telemetry wires pass, but with laser byte errors the firmware collides at the first corner
# (the faults issue stays open for it); it joins the suite when it passes.
icam_fault_mission(faults_exp1_cable_pull RECOVER_MAX_S 2)
icam_fault_mission(faults_exp1_stream_stop RECOVER_MAX_S 2)
icam_fault_mission(faults_exp1_mix)

# One fault kind each, on room.yaml's lap (81 s simulated, 1-2 s of wall time each). Every
# one also checks that each entry injected something (fault_mission).
set(fw faults.firmware_fault_counters.2)  # the SLAM board's FaultCounters
icam_fault_mission(faults_room_gust TIMEOUT 120)
icam_fault_mission(faults_room_door TIMEOUT 120 EXPECT "faults.entries.door.door_open_fraction==1")
icam_fault_mission(faults_room_stuck_ranges TIMEOUT 120 EXPECT "faults.entries.stuck_ranges.injected==4")
icam_fault_mission(faults_room_repeat_stamps TIMEOUT 120
  EXPECT "faults.entries.repeat_stamps.injected==8" "${fw}.laser_timeouts>=1")
icam_fault_mission(faults_room_stamp_jump TIMEOUT 120 EXPECT "faults.hokuyo.stamp_jumps_sent==2")
icam_fault_mission(faults_room_reboot_scip11 TIMEOUT 120 RECOVER_MAX_S 2
  EXPECT "faults.entries.reboot.scip11_replies>=1" "${fw}.laser_timeouts>=1")
icam_fault_mission(faults_room_baro_stuck TIMEOUT 120)
icam_fault_mission(faults_room_baro_noise TIMEOUT 120)
icam_fault_mission(faults_room_yaw_jump TIMEOUT 120)
icam_fault_mission(faults_room_battery_sag TIMEOUT 120)
icam_fault_mission(faults_room_pilot_take_over TIMEOUT 120)
# Shipped but out of CI, because the firmware does not survive them (fly them by hand with
# `benchrig run fixtures/scenarios/NAME.yaml`; each file's header says what happens):
# - faults_room_stuck_ranges_long (40 stuck scans, ~8 s): nothing notices frozen ranges; the
#   vehicle hits the east wall at t = 18.5 s (8 scans already cost the mission).
# - faults_room_repeat_stamps_long (20 scans, ~4 s): the scans are refused and laser timeouts
#   counted, but the vehicle flies on without scans into the east wall at t = 19 s.
# - faults_room_yaw_jump_large (80 deg): the heading prediction takes the vehicle's yaw jump
#   and the heading locks 90 deg off (heading rms 87 deg, mission not complete).
