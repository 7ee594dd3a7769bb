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
function(icam_fault_mission name)
  cmake_parse_arguments(F "" "RECOVER_MAX_S" "" ${ARGN})
  set(args --benchrig $<TARGET_FILE:benchrig> --scenario ${fault_scenarios}/${name}.yaml
      --out ${CMAKE_BINARY_DIR}/fault_runs/${name})
  if(F_RECOVER_MAX_S)
    list(APPEND args --recover-max-s ${F_RECOVER_MAX_S})
  endif()
  add_test(NAME faults.${name} COMMAND fault_mission ${args})
  set_tests_properties(faults.${name} PROPERTIES LABELS "faults;mission" TIMEOUT 900)
endfunction()
# faults_exp1_byte_errors (1e-3 on every wire) is flown by hand for now: the vehicle and
# telemetry wires pass, but with laser byte errors the firmware collides at the first corner
# (the faults issue stays open for it); it joins the suite when it passes.
icam_fault_mission(faults_exp1_cable_pull RECOVER_MAX_S 2)
icam_fault_mission(faults_exp1_stream_stop RECOVER_MAX_S 2)
icam_fault_mission(faults_exp1_mix)
