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
set(fw faults.firmware_fault_counters.2)  # the SLAM board's FaultCounters
# The fault table's tool (scripts/fault_table) on hand-made run folders.
add_test(NAME faults.fault_table
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/fault_table_test.py ${PROJECT_SOURCE_DIR}/scripts/fault_table)
set_tests_properties(faults.fault_table PROPERTIES LABELS "faults;rig")
# exp1 with 1e-3 byte errors on every wire: the SCIP client repairs damaged data lines
# (max_repaired_lines) instead of dropping the block, and a damaged block is not a stall.
icam_fault_mission(faults_exp1_byte_errors EXPECT "${fw}.laser_repaired_scans>=50")
icam_fault_mission(faults_exp1_cable_pull RECOVER_MAX_S 2)
icam_fault_mission(faults_exp1_stream_stop RECOVER_MAX_S 2)
icam_fault_mission(faults_exp1_mix)

# One fault kind each, on room.yaml's lap (81 s simulated, 1-2 s of wall time each). Every
# one also checks that each entry injected something (fault_mission).
icam_fault_mission(faults_room_gust TIMEOUT 120)
icam_fault_mission(faults_room_door TIMEOUT 120 EXPECT "faults.entries.door.door_open_fraction==1")
icam_fault_mission(faults_room_stuck_ranges TIMEOUT 120
  EXPECT "faults.entries.stuck_ranges.injected==4" "${fw}.laser_frozen_scans==4")
icam_fault_mission(faults_room_repeat_stamps TIMEOUT 120
  EXPECT "faults.entries.repeat_stamps.injected==8" "${fw}.laser_timeouts>=1")
# 20 repeated stamps (~4 s): the SLAM board's ScanHealth flags the pose invalid, the nav
# board hovers until stamps advance again (3 good scans), then completes the lap.
icam_fault_mission(faults_room_repeat_stamps_long TIMEOUT 120
  EXPECT "faults.entries.repeat_stamps.injected==20" "${fw}.laser_timeouts>=1"
         "${fw}.laser_repeated_stamps>=10")
icam_fault_mission(faults_room_stamp_jump TIMEOUT 120
  EXPECT "faults.hokuyo.stamp_jumps_sent==2" "${fw}.laser_stamp_jumps>=2")
icam_fault_mission(faults_room_reboot_scip11 TIMEOUT 120 RECOVER_MAX_S 2
  EXPECT "faults.entries.reboot.scip11_replies>=1" "${fw}.laser_timeouts>=1")
# The nav board's VehicleHealth (target/apps/vehicle_health.h), through the board link's
# NavFaults into the SLAM board's FaultCounters: a frozen barometer is one episode (the
# altitude loop holds its trim meanwhile); 0.1 m of barometer noise is not a freeze.
icam_fault_mission(faults_room_baro_stuck TIMEOUT 120 EXPECT "${fw}.baro_stuck==1")
icam_fault_mission(faults_room_baro_noise TIMEOUT 120 EXPECT "${fw}.baro_stuck==0")
icam_fault_mission(faults_room_yaw_jump TIMEOUT 120 EXPECT "${fw}.vehicle_yaw_jumps==1")
# 80 deg: the SLAM board gates the IMU yaw change (VehicleYawGate), so the jump
# does not steer the heading histogram's 90 deg ambiguity.
icam_fault_mission(faults_room_yaw_jump_large TIMEOUT 120 EXPECT "${fw}.vehicle_yaw_jumps==1")
# 0.75 V low: reported (battery_low), the lap goes on; 2 V low: critical, the nav board ends
# the mission and holds (the scenario passes when the mission is not complete).
icam_fault_mission(faults_room_battery_sag TIMEOUT 120 EXPECT "${fw}.battery_low==1" "${fw}.battery_critical==0")
icam_fault_mission(faults_room_battery_critical TIMEOUT 120
  EXPECT "${fw}.battery_critical==1" "${fw}.battery_low>=1")
# One take-over of 1 s (5 control periods in manual: 1.0 s, in 0.1 s units). No yaw jump is
# injected: the IMU yaw's own wander in the turns (0.205 rad in 200 ms at 0.6 rad/s, seed 3)
# must not count as one (target/apps/vehicle_yaw_gate.h, max_wander_rad).
icam_fault_mission(faults_room_pilot_take_over TIMEOUT 120
  EXPECT "${fw}.pilot_take_overs==1" "${fw}.pilot_manual_ds>=9" "${fw}.pilot_manual_ds<=12"
         "${fw}.vehicle_yaw_jumps==0")
# 40 stuck scans (~8 s blind on the first leg): the SLAM board flags the pose invalid, the nav
# board brakes against the velocity it had (target/apps/blind_brake.h: 0.3 m/s below 0.05 m/s
# in 1.4 s, 0.42 m travelled blind instead of 1.6 m coasting at zero tilt), hovers, and the
# SLAM finds the offset when the scans return; the lap completes.
icam_fault_mission(faults_room_stuck_ranges_long TIMEOUT 120
  EXPECT "faults.entries.stuck_ranges.injected==40" "${fw}.laser_frozen_scans==40")

# The pty integration once under AddressSanitizer and UndefinedBehaviorSanitizer: a second
# build of benchrig and icam-host only (build_sanitized.cmake, in build/sanitized), then
# room.yaml's lap with both sanitized (run_sanitized.cmake). Not cheap: the sub-build is 165
# compile steps, 10.7 min of CPU (14.5 min wall on the loaded 2-core dev box, no ccache), so a
# CI run takes about twice as long with it; the issue asks for it in CI and the 90 min limit
# allows it, so it is on. -DICAM_SANITIZED_PTY=OFF leaves it out of a quick local run.
option(ICAM_SANITIZED_PTY "run one pty mission under ASan/UBSan (a second, sanitized build)" ON)
if(ICAM_SANITIZED_PTY)
  set(san_dir ${CMAKE_BINARY_DIR}/sanitized)
  set(san_args -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DSAN_DIR=${san_dir}
               -DCXX=${CMAKE_CXX_COMPILER} -DCC=${CMAKE_C_COMPILER})
  if(CMAKE_CXX_COMPILER_LAUNCHER)
    list(APPEND san_args -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
  endif()
  add_test(NAME faults.sanitized.build
           COMMAND ${CMAKE_COMMAND} ${san_args} -P ${CMAKE_CURRENT_SOURCE_DIR}/build_sanitized.cmake)
  # RUN_SERIAL: the build keeps both cores busy for minutes, and the wall-clock tests that run
  # beside it (the conformance suites time replies against 140 ms) would measure the load.
  set_tests_properties(faults.sanitized.build PROPERTIES LABELS "faults;sanitized"
                       FIXTURES_SETUP sanitized_pty TIMEOUT 1800 RUN_SERIAL TRUE)
  add_test(NAME faults.sanitized.room
           COMMAND ${CMAKE_COMMAND} -DSAN_DIR=${san_dir} -DSCENARIO=${fault_scenarios}/room.yaml
                   -DOUT=${CMAKE_BINARY_DIR}/fault_runs/sanitized_room -P ${CMAKE_CURRENT_SOURCE_DIR}/run_sanitized.cmake)
  set_tests_properties(faults.sanitized.room PROPERTIES LABELS "faults;sanitized;mission"
                       FIXTURES_REQUIRED sanitized_pty TIMEOUT 600)
endif()
