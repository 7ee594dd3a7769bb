# benchrig, the rig's command line (CLI11).
add_executable(benchrig benchrig_main.cpp run_command.cpp ports_command.cpp conform_command.cpp hokuyo_command.cpp replay_command.cpp)
set_target_properties(benchrig PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON)
target_compile_options(benchrig PRIVATE ${ICAM_WARNINGS})
target_include_directories(benchrig PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(benchrig PRIVATE rig_sim rig_transport rig_conform rig_replay rig_replay_wire rig_devices_hokuyo_world rig_scenario CLI11::CLI11)
# The mission spawns the host build: build it with benchrig.
add_dependencies(benchrig icam-host)
