# benchrig from the outside (label `faults`): bad command lines and bad scenario files
# (exit 2 and where), and runs killed mid-way (the run folder complete up to then).
icam_test(cli_bad_input_test
  SOURCES bad_input_test.cpp
  LABELS faults cli)
target_compile_definitions(cli_bad_input_test PRIVATE BENCHRIG_PATH="$<TARGET_FILE:benchrig>")
add_dependencies(cli_bad_input_test benchrig)

find_package(nlohmann_json REQUIRED)
icam_test(cli_kill_test
  SOURCES kill_test.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS faults cli
  TIMEOUT 300)
target_compile_definitions(cli_kill_test PRIVATE BENCHRIG_PATH="$<TARGET_FILE:benchrig>")
add_dependencies(cli_kill_test benchrig icam-host)

# `benchrig hokuyo --world` as a process, a SCIP client over its pty; its usage errors.
icam_test(cli_hokuyo_test
  SOURCES hokuyo_cli_test.cpp
  LIBS rig_conform rig_sim
  LABELS rig cli)
target_compile_definitions(cli_hokuyo_test PRIVATE BENCHRIG_PATH="$<TARGET_FILE:benchrig>")
add_dependencies(cli_hokuyo_test benchrig)
