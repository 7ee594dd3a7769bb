# Tests of target/heading and target/slam on synthetic scans (tests/target/slam/sim_world.*).
add_library(icam_test_sim_world STATIC sim_world.cpp)
set_target_properties(icam_test_sim_world PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON)
target_compile_options(icam_test_sim_world PRIVATE ${ICAM_WARNINGS})
target_include_directories(icam_test_sim_world PUBLIC ${PROJECT_SOURCE_DIR})

# Reader of the real CARMEN logs in ../shared/datasets (gzip).
find_package(ZLIB REQUIRED)
add_library(icam_test_carmen_log STATIC carmen_log.cpp)
set_target_properties(icam_test_carmen_log PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON)
target_compile_options(icam_test_carmen_log PRIVATE ${ICAM_WARNINGS})
target_include_directories(icam_test_carmen_log PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(icam_test_carmen_log PUBLIC ZLIB::ZLIB)

icam_test(target_heading_tests
  SOURCES heading_test.cpp heading_real_log_test.cpp heading_prediction_test.cpp scan_rotation_test.cpp
  LIBS icam_target_heading icam_test_sim_world icam_test_carmen_log
  LABELS target)

icam_test(target_slam_tests
  SOURCES stages_test.cpp motion_test.cpp line_map_test.cpp loop_test.cpp param_check_test.cpp
          wall_ends_test.cpp far_walls_test.cpp motion_prior_test.cpp scan_translation_test.cpp
          measurement_gap_test.cpp loop_closure_test.cpp see_through_test.cpp scan_icp_test.cpp
  LIBS icam_target_slam icam_target_heading icam_test_sim_world
  LABELS target
  TIMEOUT 300)
