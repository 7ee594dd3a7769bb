// The nav tables' defaults pass their own range checks, and each kind of bad value is caught
// with the field named.
#include "target/nav/param_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace icam::nav {
namespace {

TEST(NavParamCheck, DefaultsPass) {
  EXPECT_TRUE(check(WallSensingParams{}).ok()) << check(WallSensingParams{}).field;
  EXPECT_TRUE(check(MissionEndParams{}).ok());
  EXPECT_TRUE(check(WallFollowerParams{}).ok()) << check(WallFollowerParams{}).field;
}

TEST(NavParamCheck, BadValuesAreNamed) {
  WallFollowerParams p;
  p.speed_mps = 3.0f;
  auto issue = check(p);
  EXPECT_EQ(issue.error, ParamError::kOutOfRange);
  EXPECT_EQ(std::string(issue.field), "nav.speed_mps");

  p = WallFollowerParams{};
  p.wall_distance_m = NAN;
  EXPECT_EQ(check(p).error, ParamError::kNotFinite);

  p = WallFollowerParams{};
  p.max_stop_s = 1.0f;  // shorter than a normal stop (settle_periods alone is 1 s)
  issue = check(p);
  EXPECT_EQ(issue.error, ParamError::kOutOfRange);
  EXPECT_EQ(std::string(issue.field), "nav.max_stop_s");

  p = WallFollowerParams{};
  p.end.return_radius_m = 4.0f;
  p.end.leave_distance_m = 3.0f;
  issue = check(p);
  EXPECT_EQ(issue.error, ParamError::kInconsistent);
  EXPECT_EQ(std::string(issue.field), "end.return_radius_m");

  WallSensingParams w;
  w.opening_min_width_m = 6.0f;  // in range, but longer than the 5 m window it is sought in
  issue = check(w);
  EXPECT_EQ(issue.error, ParamError::kInconsistent);
  EXPECT_EQ(std::string(issue.field), "walls.opening_min_width_m");
}

}  // namespace
}  // namespace icam::nav
