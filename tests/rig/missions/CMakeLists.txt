# Missions end to end (label `mission`): `benchrig run` spawns `icam-host` as a separate
# process over ptys in lockstep, flies the scenario and exits 0 only when every pass
# criterion the scenario states is met (report.json in the run folder says which failed).
set(missions_dir ${PROJECT_SOURCE_DIR}/fixtures/scenarios)
set(runs_dir ${CMAKE_BINARY_DIR}/mission_runs)

function(icam_mission name scenario)
  cmake_parse_arguments(M "" "SEED;TIMEOUT" "" ${ARGN})
  set(args run ${missions_dir}/${scenario}.yaml --out ${runs_dir}/${name} --quiet)
  if(M_SEED)
    list(APPEND args --seed ${M_SEED})
  endif()
  if(NOT M_TIMEOUT)
    set(M_TIMEOUT 900)
  endif()
  add_test(NAME mission.${name} COMMAND $<TARGET_FILE:benchrig> ${args})
  set_tests_properties(mission.${name} PROPERTIES LABELS "mission" TIMEOUT ${M_TIMEOUT})
endfunction()

# The paper's first experiment on its own seed and five other seeds, and the plain room.
icam_mission(exp1 exp1)
foreach(seed 11 12 13 14 15)
  icam_mission(exp1_seed${seed} exp1 SEED ${seed})
endforeach()
icam_mission(room room)
# exp2, office and hall are flown by hand for now (`benchrig run fixtures/scenarios/exp2.yaml`):
# they complete (exp2, office) but fail their map criteria, because the firmware's x estimate
# freezes at take-off when no wall across the corridor is in view (see the missions issue's
# notes); they join this list when they pass, rather than sit here failing every CI run.

# The wall clock against a firmware the rig did not start (`benchrig run --target external`):
# the test starts icam-host itself from the command the rig prints, over ptys at named paths
# (the room, 45 s) and with the telemetry as UDP datagrams (12 s).
find_package(nlohmann_json REQUIRED)
icam_test(mission_external_target_test
  SOURCES external_target_test.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS mission
  TIMEOUT 300)
target_compile_definitions(mission_external_target_test PRIVATE
  BENCHRIG_PATH="$<TARGET_FILE:benchrig>" ICAM_HOST_PATH="$<TARGET_FILE:icam-host>")
add_dependencies(mission_external_target_test benchrig icam-host)

# `--target serial` without hardware: the serial code path with ptys from the opener, a
# telemetry port that vanishes mid-flight and comes back (14 s of flight).
icam_test(mission_serial_path_test
  SOURCES serial_path_test.cpp
  LIBS rig_sim nlohmann_json::nlohmann_json
  LABELS mission
  TIMEOUT 300)
target_compile_definitions(mission_serial_path_test PRIVATE ICAM_HOST_PATH="$<TARGET_FILE:icam-host>")
add_dependencies(mission_serial_path_test icam-host)
