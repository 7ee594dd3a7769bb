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

  // The receding-wall test's table: each field range-checked and named.
  w = WallSensingParams{};
  w.opening_continuation_tol_m = 2.0f;  // would take the far walls of a real opening as the wall
  issue = check(w);
  EXPECT_EQ(issue.error, ParamError::kOutOfRange);
  EXPECT_EQ(std::string(issue.field), "walls.opening_continuation_tol_m");
  w = WallSensingParams{};
  w.opening_max_continuation = 1.5f;
  EXPECT_EQ(std::string(check(w).field), "walls.opening_max_continuation");
  w = WallSensingParams{};
  w.opening_edge_min_points = 1;  // one point makes no line
  EXPECT_EQ(std::string(check(w).field), "walls.opening_edge_min_points");
  w = WallSensingParams{};
  w.opening_edge_fit_m = NAN;
  EXPECT_EQ(check(w).error, ParamError::kNotFinite);
  EXPECT_EQ(std::string(check(w).field), "walls.opening_edge_fit_m");
  w = WallSensingParams{};
  w.opening_check_m = 0.0f;
  EXPECT_EQ(std::string(check(w).field), "walls.opening_check_m");
}

}  // namespace
}  // namespace icam::nav
