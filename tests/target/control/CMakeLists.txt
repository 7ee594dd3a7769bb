# Tests of target/control: unit tests of the pieces and closed-loop responses against a small
# test-only copy of the AR100B model (ar100b_test_model.h).
icam_test(target_control_tests
  SOURCES
    pid_axis_test.cpp
    dead_zone_test.cpp
    step_response_test.cpp
    saturation_and_dead_zone_test.cpp
    handover_test.cpp
    param_check_test.cpp
    velocity_estimator_test.cpp
    attitude_mean_test.cpp
  LIBS icam_target_control
  LABELS target)
