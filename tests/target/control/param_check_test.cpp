// The controllers' defaults pass their own range checks, and each kind of bad value is caught
// with the table named.
#include "target/control/param_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace icam::control {
namespace {

TEST(ControlParamCheck, DefaultsPass) {
  const auto issue = check(FlightControllerParams{});
  EXPECT_TRUE(issue.ok()) << issue.field;
}

TEST(ControlParamCheck, BadValuesAreNamed) {
  FlightControllerParams p;
  p.altitude.kp = -1.0f;
  auto issue = check(p);
  EXPECT_EQ(issue.error, ParamError::kOutOfRange);
  EXPECT_EQ(std::string(issue.field), "altitude");

  p = FlightControllerParams{};
  p.climb_dead_zone = DeadZoneParams{0.3f, 0.1f};
  issue = check(p);
  EXPECT_EQ(issue.error, ParamError::kInconsistent);
  EXPECT_EQ(std::string(issue.field), "climb_dead_zone");

  p = FlightControllerParams{};
  p.horizontal.max_speed_mps = INFINITY;
  issue = check(p);
  EXPECT_EQ(issue.error, ParamError::kNotFinite);
  EXPECT_EQ(std::string(issue.field), "horizontal.max_speed_mps");

  p = FlightControllerParams{};
  p.horizontal.velocity_estimate.drag_per_m = 3.0f;
  issue = check(p);
  EXPECT_EQ(issue.error, ParamError::kOutOfRange);
  EXPECT_EQ(std::string(issue.field), "horizontal.velocity_estimate.drag_per_m");

  p = FlightControllerParams{};
  p.horizontal.velocity_estimate.pose_velocity_gain = 0.0f;
  EXPECT_EQ(std::string(check(p).field), "horizontal.velocity_estimate.pose_velocity_gain");

  p = FlightControllerParams{};
  p.horizontal.dead_reckoning_max_stick = NAN;
  issue = check(p);
  EXPECT_EQ(issue.error, ParamError::kNotFinite);
  EXPECT_EQ(std::string(issue.field), "horizontal.dead_reckoning_max_stick");

  p = FlightControllerParams{};
  p.yaw.out_min = 0.0f;
  p.yaw.out_max = 0.0f;
  EXPECT_EQ(check(p).error, ParamError::kInconsistent);
}

}  // namespace
}  // namespace icam::control
