// The wall follower's decisions on scripted inputs (no physics): which phase follows which,
// what the setpoints say, and the override and bad-input rules.
#include "target/nav/wall_follower.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "target/control/angle.h"

namespace icam::nav {
namespace {

constexpr float kDt = 0.2f;

NavInput at(float x, float y, float yaw, float z = 1.0f) {
  NavInput in;
  in.x_m = x;
  in.y_m = y;
  in.yaw_rad = yaw;
  in.z_m = z;
  in.walls_fresh = true;
  in.walls.left_valid = true;
  in.walls.left_m = 1.75f;
  return in;
}

// Turns the scripted vehicle at 0.5 rad/s (0.1 rad a period) from `from` to `to`, then holds
// it there until the phase changes or `max_periods` passed; returns the periods held still.
int rotate_and_wait(WallFollower& f, float x, float y, float from, float to, NavOutput* out, int max_periods = 40) {
  const float step = to > from ? 0.1f : -0.1f;
  const MissionPhase phase = f.phase();
  for (float yaw = from; (step > 0) ? yaw < to : yaw > to; yaw += step) *out = f.step(at(x, y, yaw), kDt);
  int held = 0;
  while (f.phase() == phase && held < max_periods) {
    *out = f.step(at(x, y, to), kDt);
    ++held;
  }
  return held;
}

// Takes off (already at altitude) and returns in the follow phase.
WallFollower following(const NavInput& in, const WallFollowerParams& p = {}) {
  WallFollower f(p);
  for (int i = 0; i < 10 && f.phase() != MissionPhase::kFollow; ++i) f.step(in, kDt);
  return f;
}

TEST(WallFollowerLogic, TakeoffClimbsOverTheStartThenFollows) {
  WallFollower f;
  NavOutput out = f.step(at(2.0f, 3.0f, 0.0f, 0.0f), kDt);
  EXPECT_EQ(out.phase, MissionPhase::kTakeoff);
  EXPECT_TRUE(out.commanding);
  EXPECT_FLOAT_EQ(out.setpoint.x_m, 2.0f);
  EXPECT_FLOAT_EQ(out.setpoint.y_m, 3.0f);
  EXPECT_FLOAT_EQ(out.setpoint.z_m, 1.0f);
  EXPECT_FLOAT_EQ(out.setpoint.vx_mps, 0.0f);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(f.step(at(2.0f, 3.0f, 0.0f, 0.5f), kDt).phase, MissionPhase::kTakeoff);
  for (int i = 0; i < 4; ++i) f.step(at(2.0f, 3.0f, 0.0f, 0.95f), kDt);
  EXPECT_EQ(f.step(at(2.0f, 3.0f, 0.0f, 0.95f), kDt).phase, MissionPhase::kFollow);
}

TEST(WallFollowerLogic, FollowSetpointIsSpeedAlongAndTheLineAcross) {
  auto f = following(at(0, 0, 0));
  NavInput in = at(1.0f, 0.0f, 0.0f);
  in.walls.left_m = 1.95f;  // 0.2 m too far from the wall: the line is 0.2 m to the left
  NavOutput out;
  for (int i = 0; i < 30; ++i) out = f.step(in, kDt);
  EXPECT_EQ(out.phase, MissionPhase::kFollow);
  EXPECT_FLOAT_EQ(out.setpoint.x_m, 1.0f);  // along: no position error, only the feed-forward
  EXPECT_NEAR(out.setpoint.y_m, 0.2f, 1e-3f);
  EXPECT_FLOAT_EQ(out.setpoint.vx_mps, 0.3f);
  EXPECT_FLOAT_EQ(out.setpoint.vy_mps, 0.0f);
  EXPECT_FLOAT_EQ(out.setpoint.yaw_rad, 0.0f);
  EXPECT_FALSE(out.turning);
}

TEST(WallFollowerLogic, FliesAlongTheAxisNearestTheStartYaw) {
  auto f = following(at(0, 0, 1.4f));  // ~80°: the walls' y axis
  const NavOutput out = f.step(at(0, 0, 1.4f), kDt);
  EXPECT_NEAR(out.setpoint.yaw_rad, control::kHalfPi, 1e-6f);
  EXPECT_NEAR(out.setpoint.vx_mps, 0.0f, 1e-6f);
  EXPECT_NEAR(out.setpoint.vy_mps, 0.3f, 1e-6f);
  EXPECT_TRUE(out.turning) << "10° off its axis";
}

TEST(WallFollowerLogic, LateralCorrectionIsBounded) {
  auto f = following(at(0, 0, 0));
  NavInput in = at(0, 0, 0);
  in.walls.left_m = 3.9f;  // a bad report
  const NavOutput out = f.step(in, kDt);
  EXPECT_LE(out.setpoint.y_m, 0.75f + 1e-5f);
}

TEST(WallFollowerLogic, OpeningCountsOnlyAfterTheWallWasSeen) {
  auto f = following(at(0, 0, 0));
  NavInput open = at(0, 0, 0);
  open.walls.left_valid = false;
  open.walls.opening_left = true;
  open.walls.opening_start_m = -1.0f;
  open.walls.opening_length_m = 5.0f;
  // Right after takeoff (or a left turn) there may be no wall yet: the "opening" is ignored.
  for (int i = 0; i < 20; ++i) EXPECT_EQ(f.step(open, kDt).phase, MissionPhase::kFollow) << i;
  for (int i = 0; i < 5; ++i) f.step(at(0, 0, 0), kDt);
  open.walls.opening_start_m = 0.5f;
  EXPECT_EQ(f.step(open, kDt).phase, MissionPhase::kTurnLeftIntoOpening);
}

TEST(WallFollowerLogic, LeftTurnHappensPastTheEdge) {
  auto f = following(at(0, 0, 0));
  for (int i = 0; i < 5; ++i) f.step(at(0, 0, 0), kDt);
  NavInput open = at(0, 0, 0);
  open.walls.opening_left = true;
  open.walls.opening_start_m = 1.0f;  // edge 1 m ahead: turn point at 1 + 1.75
  open.walls.opening_length_m = 3.0f;
  NavOutput out = f.step(open, kDt);
  ASSERT_EQ(out.phase, MissionPhase::kTurnLeftIntoOpening);
  EXPECT_FLOAT_EQ(out.setpoint.vx_mps, 0.3f) << "still flying to the turn point";
  out = f.step(at(2.7f, 0, 0), kDt);
  EXPECT_FLOAT_EQ(out.setpoint.vx_mps, 0.3f);
  out = f.step(at(2.76f, 0, 0), kDt);
  EXPECT_FLOAT_EQ(out.setpoint.vx_mps, 0.0f) << "stopping";
  EXPECT_NEAR(out.setpoint.x_m, 2.75f, 1e-5f);
  EXPECT_FLOAT_EQ(out.setpoint.yaw_rad, 0.0f) << "no rotation before it has stopped";
  // Nav's speed estimate is a low-pass of the position differences (the scripted pose jumped
  // 2.7 m): the rotation starts once it reads still for settle_periods.
  int periods = 0;
  while (out.setpoint.yaw_rad == 0.0f && periods < 40) {
    out = f.step(at(2.75f, 0, 0), kDt);
    ++periods;
  }
  EXPECT_LT(periods, 40);
  EXPECT_GE(periods, 5);
  EXPECT_NEAR(out.setpoint.yaw_rad, control::kHalfPi, 1e-6f);
  EXPECT_TRUE(out.turning);
  const int held = rotate_and_wait(f, 2.75f, 0, 0.0f, control::kHalfPi, &out);
  EXPECT_GE(held, 5) << "settle_periods within the yaw tolerance";
  EXPECT_LT(held, 12) << "the yaw-rate estimate's lag plus settle_periods";
  EXPECT_EQ(out.phase, MissionPhase::kFollow);
  EXPECT_NEAR(out.setpoint.vy_mps, 0.3f, 1e-6f);
  EXPECT_NEAR(out.setpoint.x_m, 2.75f, 1e-5f) << "the new left wall is the edge, 1.75 m to the west";
  EXPECT_FALSE(out.turning);
}

TEST(WallFollowerLogic, BlockedAheadWinsOverAnOpening) {
  auto f = following(at(0, 0, 0));
  for (int i = 0; i < 5; ++i) f.step(at(0, 0, 0), kDt);
  NavInput in = at(0, 0, 0);
  in.walls.opening_left = true;
  in.walls.opening_start_m = 0.0f;
  in.walls.front_valid = true;
  in.walls.front_m = 1.5f;
  EXPECT_EQ(f.step(in, kDt).phase, MissionPhase::kTurnRightOnSpot);
}

TEST(WallFollowerLogic, RightTurnWaitsForStopThenForTheYawToSettle) {
  auto f = following(at(5.0f, 0, 0));
  NavInput in = at(5.0f, 0, 0);
  in.walls.front_valid = true;
  in.walls.front_m = 1.7f;
  NavOutput out = f.step(in, kDt);
  ASSERT_EQ(out.phase, MissionPhase::kTurnRightOnSpot);
  EXPECT_FALSE(out.turning) << "stopping is not turning: SLAM still maps";
  // Still drifting at 0.3 m/s: no rotation yet.
  for (int i = 1; i <= 10; ++i) {
    out = f.step(at(5.0f + 0.06f * i, 0, 0), kDt);
    EXPECT_FLOAT_EQ(out.setpoint.yaw_rad, 0.0f);
  }
  int periods = 0;
  while (out.setpoint.yaw_rad == 0.0f && periods < 30) {
    out = f.step(at(5.6f, 0, 0), kDt);
    ++periods;
  }
  EXPECT_GE(periods, 5) << "settle_periods at rest";
  EXPECT_LT(periods, 15) << "the speed estimate's lag (0.4 s) plus settle_periods";
  EXPECT_NEAR(out.setpoint.yaw_rad, -control::kHalfPi, 1e-6f);
  EXPECT_TRUE(out.turning);
  // The yaw overshoots by 0.1 rad (outside the 0.05 tolerance) and comes back.
  for (float yaw = 0.0f; yaw > -control::kHalfPi - 0.1f; yaw -= 0.1f) out = f.step(at(5.6f, 0, yaw), kDt);
  for (int i = 0; i < 10; ++i) {
    out = f.step(at(5.6f, 0, -control::kHalfPi - 0.1f), kDt);
    EXPECT_EQ(out.phase, MissionPhase::kTurnRightOnSpot) << "outside the tolerance";
  }
  const int held = rotate_and_wait(f, 5.6f, 0, -control::kHalfPi - 0.1f, -control::kHalfPi, &out);
  EXPECT_GE(held, 5);
  EXPECT_LT(held, 12);
  EXPECT_EQ(out.phase, MissionPhase::kFollow);
  EXPECT_NEAR(out.setpoint.vy_mps, -0.3f, 1e-6f);
}

// The stop test takes the controllers' velocity when the input carries it (the autopilot
// gives it): the differenced pose reads 2v, 0, 2v, 0 when the pose comes every other period
// (the URG-04LX), and nothing at all on an axis the SLAM does not measure. Here the two
// disagree on purpose: the given velocity decides.
TEST(WallFollowerLogic, StopSettlesOnTheGivenVelocityNotOnThePoseDifference) {
  for (const bool moving : {false, true}) {
    auto f = following(at(5.0f, 0, 0));
    NavInput in = at(5.0f, 0, 0);
    in.walls.front_valid = true;
    in.walls.front_m = 1.7f;
    NavOutput out = f.step(in, kDt);
    ASSERT_EQ(out.phase, MissionPhase::kTurnRightOnSpot);
    int periods = 0;
    while (out.setpoint.yaw_rad == 0.0f && periods < 40) {
      // moving: the pose stands (a dead-reckoned axis whose SLAM x lags), the vehicle does
      // not; at rest: the pose jitters by 3 cm a period (0.15 m/s differenced).
      NavInput still = at(moving ? 5.6f : 5.6f + ((periods % 2 == 0) ? 0.03f : 0.0f), 0, 0);
      still.velocity_valid = true;
      still.vx_mps = moving ? 0.2f : 0.01f;
      out = f.step(still, kDt);
      ++periods;
    }
    if (moving) {
      EXPECT_EQ(periods, 40) << "still moving by the given velocity: no rotation";
    } else {
      EXPECT_LT(periods, 10) << "settle_periods on the given velocity";
    }
  }
}

// A stop whose speed never reads settled (the hall: the velocity loop in a limit cycle at
// 0.1 m/s held the vehicle 75 s before a turn) turns after max_stop_s anyway, and counts it.
TEST(WallFollowerLogic, AStopThatNeverSettlesTurnsAfterMaxStopAndIsCounted) {
  WallFollowerParams p;
  auto f = following(at(5.0f, 0, 0), p);
  NavInput in = at(5.0f, 0, 0);
  in.walls.front_valid = true;
  in.walls.front_m = 1.7f;
  NavOutput out = f.step(in, kDt);
  ASSERT_EQ(out.phase, MissionPhase::kTurnRightOnSpot);
  const int max_periods = static_cast<int>(std::lround(p.max_stop_s / kDt));
  int periods = 0;  // stopping periods after the one that began the turn
  while (out.setpoint.yaw_rad == 0.0f && periods < 2 * max_periods) {
    NavInput swaying = at(5.6f, 0, 0);
    swaying.velocity_valid = true;
    swaying.vx_mps = (periods % 4 < 2) ? 0.1f : -0.1f;  // above settle_speed_mps, both ways
    out = f.step(swaying, kDt);
    ++periods;
  }
  EXPECT_EQ(periods, max_periods) << "the turn starts at max_stop_s, not before, not later";
  EXPECT_NEAR(out.setpoint.yaw_rad, -control::kHalfPi, 1e-6f);
  EXPECT_TRUE(out.turning);
  EXPECT_EQ(f.stop_timeouts(), 1u);
}

TEST(WallFollowerLogic, AStopThatSettlesIsNoTimeout) {
  auto f = following(at(5.0f, 0, 0));
  NavInput in = at(5.0f, 0, 0);
  in.walls.front_valid = true;
  in.walls.front_m = 1.7f;
  NavOutput out = f.step(in, kDt);
  for (int i = 0; i < 20 && out.setpoint.yaw_rad == 0.0f; ++i) {
    NavInput still = at(5.6f, 0, 0);
    still.velocity_valid = true;
    still.vx_mps = 0.01f;
    out = f.step(still, kDt);
  }
  EXPECT_NEAR(out.setpoint.yaw_rad, -control::kHalfPi, 1e-6f);
  EXPECT_EQ(f.stop_timeouts(), 0u);
}

TEST(WallFollowerLogic, NoWallReportsForTooLongHolds) {
  auto f = following(at(0, 0, 0));
  NavInput stale = at(1.0f, 0, 0);
  stale.walls_fresh = false;
  NavOutput out;
  for (int i = 0; i < 10; ++i) out = f.step(stale, kDt);  // 2 s: still flying
  EXPECT_EQ(out.phase, MissionPhase::kFollow);
  out = f.step(stale, kDt);
  EXPECT_EQ(out.phase, MissionPhase::kHold);
  EXPECT_FLOAT_EQ(out.setpoint.vx_mps, 0.0f);
  for (int i = 0; i < 30; ++i) EXPECT_EQ(f.step(stale, kDt).phase, MissionPhase::kHold);
  for (int i = 0; i < 10; ++i) out = f.step(at(1.0f, 0, 0), kDt);
  EXPECT_EQ(out.phase, MissionPhase::kFollow);
}

TEST(WallFollowerLogic, ManualStopsCommandingThenHoldsThenResumes) {
  auto f = following(at(0, 0, 0));
  NavInput man = at(3.0f, -0.5f, 1.3f, 1.4f);
  man.manual = true;
  NavOutput out;
  for (int i = 0; i < 10; ++i) {
    out = f.step(man, kDt);
    EXPECT_FALSE(out.commanding);
    EXPECT_EQ(out.phase, MissionPhase::kHold);
    EXPECT_FALSE(out.handover);
  }
  NavInput back = at(3.0f, -0.5f, 1.3f, 1.4f);
  out = f.step(back, kDt);
  EXPECT_TRUE(out.commanding);
  EXPECT_TRUE(out.handover);
  EXPECT_EQ(out.phase, MissionPhase::kHold);
  // Holds where the pilot left it, at its altitude and yaw: no setpoint step.
  EXPECT_FLOAT_EQ(out.setpoint.x_m, 3.0f);
  EXPECT_FLOAT_EQ(out.setpoint.y_m, -0.5f);
  EXPECT_FLOAT_EQ(out.setpoint.z_m, 1.4f);
  EXPECT_FLOAT_EQ(out.setpoint.yaw_rad, 1.3f);
  EXPECT_FALSE(f.step(back, kDt).handover) << "handover is flagged once";
  for (int i = 0; i < 10; ++i) out = f.step(back, kDt);
  EXPECT_EQ(out.phase, MissionPhase::kFollow);
  EXPECT_NEAR(out.setpoint.yaw_rad, control::kHalfPi, 1e-6f) << "the pilot turned it: nearest axis";
  EXPECT_FLOAT_EQ(out.setpoint.z_m, 1.0f);
}

TEST(WallFollowerLogic, DoneHoldsAndStaysDoneThroughAnOverride) {
  WallFollowerParams p;
  p.end.time_limit_s = 4.0f;
  auto f = following(at(0, 0, 0), p);
  NavOutput out;
  for (int i = 0; i < 25; ++i) out = f.step(at(0.1f * i, 0, 0), kDt);
  ASSERT_EQ(out.phase, MissionPhase::kDone);
  EXPECT_EQ(out.end_reason, MissionEndReason::kTimeLimit);
  EXPECT_FLOAT_EQ(out.setpoint.vx_mps, 0.0f);
  NavInput blocked = at(2.5f, 0, 0);
  blocked.walls.front_valid = true;
  blocked.walls.front_m = 0.5f;
  EXPECT_EQ(f.step(blocked, kDt).phase, MissionPhase::kDone);
  NavInput man = blocked;
  man.manual = true;
  f.step(man, kDt);
  for (int i = 0; i < 15; ++i) out = f.step(blocked, kDt);
  EXPECT_EQ(out.phase, MissionPhase::kDone);
}

TEST(WallFollowerLogic, EndNowHoldsWhereTheVehicleIsWithTheReasonGiven) {
  auto f = following(at(0, 0, 0));
  NavOutput out;
  for (int i = 0; i < 5; ++i) out = f.step(at(0.06f * i, 0, 0), kDt);
  ASSERT_EQ(out.phase, MissionPhase::kFollow);
  ASSERT_GT(out.setpoint.vx_mps, 0.0f);
  f.end_now(at(0.3f, 0.05f, 0.01f, 1.1f), MissionEndReason::kAborted);
  out = f.step(at(0.32f, 0.05f, 0.01f, 1.1f), kDt);
  EXPECT_EQ(out.phase, MissionPhase::kDone);
  EXPECT_EQ(out.end_reason, MissionEndReason::kAborted);
  EXPECT_TRUE(out.commanding);
  EXPECT_FLOAT_EQ(out.setpoint.x_m, 0.3f);  // held where it was ended, not flown on
  EXPECT_FLOAT_EQ(out.setpoint.y_m, 0.05f);
  EXPECT_FLOAT_EQ(out.setpoint.z_m, 1.1f);
  EXPECT_FLOAT_EQ(out.setpoint.vx_mps, 0.0f);
  // A mission already over keeps its reason.
  f.end_now(at(0.3f, 0.05f, 0.01f), MissionEndReason::kTimeLimit);
  EXPECT_EQ(f.step(at(0.3f, 0.05f, 0.01f), kDt).end_reason, MissionEndReason::kAborted);
}

TEST(WallFollowerLogic, BadInputRepeatsTheLastOutputAndIsCounted) {
  auto f = following(at(0, 0, 0));
  const NavOutput good = f.step(at(1.0f, 0, 0), kDt);
  NavInput bad = at(1.0f, 0, 0);
  bad.x_m = std::numeric_limits<float>::quiet_NaN();
  const NavOutput again = f.step(bad, kDt);
  EXPECT_EQ(f.step(at(1.0f, 0, 0), 0.0f).phase, good.phase);
  EXPECT_EQ(f.rejected_inputs(), 2u);
  EXPECT_EQ(again.phase, good.phase);
  EXPECT_FLOAT_EQ(again.setpoint.x_m, good.setpoint.x_m);
  // A bad first input: nothing commanded.
  WallFollower fresh;
  EXPECT_FALSE(fresh.step(bad, kDt).commanding);
}

}  // namespace
}  // namespace icam::nav
