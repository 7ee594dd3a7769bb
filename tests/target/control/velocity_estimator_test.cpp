// The velocity estimator (target/control/velocity_estimator.h): dead reckoning from the
// attitude on an axis the SLAM does not measure, differences over the poses' stamps, no
// speed from the SLAM's correction when an axis is measured again; and the cascade closed
// around the test copy of the AR100B model along an unmeasured axis (the hall: a wall across
// the flight direction is beyond the URG-04LX's reach).
#include "target/control/velocity_estimator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "target/control/flight_controller.h"
#include "target/control/pid_axis.h"
#include "tests/target/control/closed_loop.h"

namespace icam::testing {
namespace {

using control::VelocityEstimator;
using control::VelocityInput;

constexpr float kG = 9.81f;

// The attitude the vehicle reports in the rig's convention (rig/physics/ar100b_model.cpp):
// pitch > 0 accelerates +x body, roll > 0 accelerates −y body. The test model keeps the tilt
// about each body axis as the angle that accelerates along it, so roll is its negative.
void report_attitude(const Ar100bState& s, VelocityInput* in) {
  in->pitch_rad = static_cast<float>(s.pitch_cmd);
  in->roll_rad = static_cast<float>(-s.roll_cmd);
  in->yaw_rad = static_cast<float>(s.yaw_rad);
  in->attitude_valid = true;
}

TEST(VelocityEstimator, TiltIsRotatedIntoTheWorldByTheYaw) {
  const float tilt_rad = 0.05f;
  const float dt_s = 0.2f;
  const float expected = kG * std::tan(tilt_rad) * dt_s;  // from rest: friction is zero
  {
    VelocityEstimator ve;
    VelocityInput in;
    in.x_measured = in.y_measured = false;
    in.attitude_valid = true;
    in.pitch_rad = tilt_rad;
    in.yaw_rad = static_cast<float>(M_PI / 2);  // nose along +y
    ve.update(in, dt_s);
    EXPECT_NEAR(ve.vx_mps(), 0.0f, 1e-6f);
    EXPECT_NEAR(ve.vy_mps(), expected, 1e-6f);
  }
  {
    VelocityEstimator ve;
    VelocityInput in;
    in.x_measured = in.y_measured = false;
    in.attitude_valid = true;
    in.roll_rad = tilt_rad;  // left side up: to the right, −y at yaw 0
    ve.update(in, dt_s);
    EXPECT_NEAR(ve.vx_mps(), 0.0f, 1e-6f);
    EXPECT_NEAR(ve.vy_mps(), -expected, 1e-6f);
  }
}

TEST(VelocityEstimator, DeadReckonsAnUnmeasuredAxisWhileItsPositionStandsStill) {
  // Constant forward stick; x unmeasured (the SLAM's x stands at 0), y measured.
  Ar100bTestModel model;
  VelocityEstimator ve;
  const control::Sticks u{0.08f, 0.0f, 0.15f, 0.0f};
  double worst_mps = 0.0;
  for (int k = 0; k < 300; ++k) {  // 60 s
    for (int i = 0; i < kPhysicsStepsPerPeriod; ++i) model.step(u, kPhysicsDt_s);
    VelocityInput in;
    in.x_m = 0.0f;
    in.y_m = static_cast<float>(model.state().y_m);
    in.x_measured = false;
    report_attitude(model.state(), &in);
    ve.update(in, kControlDt_s);
    if (k >= 5) worst_mps = std::max(worst_mps, std::fabs(ve.vx_mps() - model.state().vx_mps));
  }
  std::printf("[figures] dead reckoning at %.2f m/s: worst error %.3f m/s\n", model.state().vx_mps, worst_mps);
  EXPECT_GT(model.state().vx_mps, 0.5);  // it did speed up: the test is not trivially at rest
  EXPECT_LT(worst_mps, 0.05);
  EXPECT_TRUE(ve.x_dead_reckoning());
  EXPECT_FALSE(ve.y_dead_reckoning());
}

TEST(VelocityEstimator, DifferencesOverThePosesStampsAndHoldsInBetween) {
  // A pose every 400 ms (two control periods), the vehicle at 0.3 m/s, no attitude: the
  // difference alone. Per period it would read 0.6, 0, 0.6, 0; over the stamps it is 0.3.
  VelocityEstimator ve;
  for (int k = 0; k < 20; ++k) {
    const uint32_t stamp_ms = 400u * static_cast<uint32_t>(k / 2);
    VelocityInput in;
    in.x_m = 0.3f * static_cast<float>(stamp_ms) * 0.001f;
    in.stamp_ms = stamp_ms;
    in.stamped = true;
    ve.update(in, kControlDt_s);
    if (k >= 2) {
      EXPECT_NEAR(ve.vx_mps(), 0.3f, 1e-4f) << k;
    }
  }
}

TEST(VelocityEstimator, APoseTakesItsShareOfTheGap) {
  // With the attitude (level: no acceleration) a pose at 0.4 m/s pulls the estimate by
  // pose_velocity_gain of the gap, and it converges.
  control::VelocityEstimatorParams p;
  p.drag_per_m = 0.0f;
  VelocityEstimator ve(p);
  VelocityInput in;
  in.attitude_valid = true;
  in.stamped = true;
  float v = 0.0f;
  for (int k = 0; k < 40; ++k) {
    in.stamp_ms = 200u * static_cast<uint32_t>(k);
    in.x_m = 0.4f * static_cast<float>(in.stamp_ms) * 0.001f;
    ve.update(in, kControlDt_s);
    const float g = p.pose_velocity_gain;
    if (k == 0) {
      EXPECT_EQ(ve.vx_mps(), 0.0f);  // one pose: nothing to difference yet
    }
    if (k == 1) {
      EXPECT_NEAR(ve.vx_mps(), g * 0.4f, 1e-5f);  // the first difference
    }
    if (k == 2) {
      EXPECT_NEAR(ve.vx_mps(), g * 0.4f + g * (0.4f - g * 0.4f), 1e-5f);
    }
    v = ve.vx_mps();
  }
  EXPECT_NEAR(v, 0.4f, 0.01f);
}

TEST(VelocityEstimator, TheCorrectionWhenMeasuredAgainIsNoSpeed) {
  // Dead reckoning at rest, then x is measured again 1 m off the prediction: a jump of the
  // position, not a velocity (differenced it would be 5 m/s).
  VelocityEstimator ve;
  VelocityInput in;
  in.attitude_valid = true;
  in.x_measured = false;
  for (int k = 0; k < 5; ++k) ve.update(in, kControlDt_s);
  in.x_measured = true;
  in.x_m = 1.0f;
  for (int k = 0; k < 5; ++k) {
    ve.update(in, kControlDt_s);
    EXPECT_NEAR(ve.vx_mps(), 0.0f, 1e-6f) << k;
  }
  EXPECT_FALSE(ve.x_dead_reckoning());
}

// A braking from cruise with x measured (the stop before a turn): a scan every 400 ms, its
// pose used 400 ms after the scan (the URG-04LX's transfer and the SLAM step), the attitude
// exact. Returns the worst error of the estimate while the vehicle brakes and drifts on, and
// counts unmatched poses.
struct StopRun {
  double worst_mps = 0.0;
  uint32_t unmatched = 0;
};

StopRun stop_with_old_poses(bool match_pose_window) {
  constexpr int kScanPeriods = 2;   // a scan every 400 ms
  constexpr int kDelayPeriods = 2;  // its pose is used 400 ms later
  control::VelocityEstimatorParams params;
  params.match_pose_window = match_pose_window;
  VelocityEstimator ve(params);
  Ar100bTestModel model;
  model.state().vx_mps = 0.3;
  model.state().pitch_cmd = std::atan(0.495 * 0.3 * 0.3 / kG);  // the tilt that holds 0.3 m/s
  double scan_x_m[70] = {};
  StopRun r;
  constexpr int kBrakeAt = 40;     // 8 s of cruise: the estimate has converged from 0
  for (int k = 0; k < 70; ++k) {  // then the braking and 5 s on
    const float cruise = static_cast<float>(model.state().pitch_cmd / model.params().max_tilt_rad);
    const float brake = -0.25f;  // 0.6 s of it: from +0.3 m/s to about -0.1
    const control::Sticks u{k < kBrakeAt ? cruise : (k < kBrakeAt + 3 ? brake : 0.0f), 0.0f, 0.15f, 0.0f};
    for (int i = 0; i < kPhysicsStepsPerPeriod; ++i) model.step(u, kPhysicsDt_s);
    scan_x_m[k] = model.state().x_m;
    const int scan = ((k - kDelayPeriods) / kScanPeriods) * kScanPeriods;  // the newest pose usable now
    VelocityInput in;
    in.x_m = static_cast<float>(scan_x_m[scan < 0 ? 0 : scan]);
    in.y_m = 0.0f;
    in.stamp_ms = static_cast<uint32_t>((scan < 0 ? 0 : scan) * 200);
    in.stamped = true;
    in.pose_age_ms = static_cast<uint32_t>((k - (scan < 0 ? 0 : scan)) * 200);
    report_attitude(model.state(), &in);
    ve.update(in, kControlDt_s);
    if (k >= kBrakeAt) r.worst_mps = std::max(r.worst_mps, std::fabs(ve.vx_mps() - model.state().vx_mps));
  }
  EXPECT_LT(model.state().vx_mps, 0.0);  // it did brake: the test has a change to follow
  r.unmatched = ve.unmatched_poses();
  return r;
}

TEST(VelocityEstimator, AnOldPoseIsComparedWithTheEstimateOverItsOwnInterval) {
  const StopRun matched = stop_with_old_poses(true);
  const StopRun current = stop_with_old_poses(false);
  std::printf("[figures] braking from 0.3 m/s, poses 400 ms old: worst error %.3f m/s matched, %.3f m/s against the "
              "current estimate\n",
              matched.worst_mps, current.worst_mps);
  // The model is exact here: matched, an old pose agrees with what the estimate was then and
  // pulls little (what is left is the period's held attitude while the tilt swings); against
  // the current estimate it drags the braking back towards the cruise of half a second ago.
  EXPECT_LT(matched.worst_mps, 0.08);
  EXPECT_GT(current.worst_mps, 2.5 * matched.worst_mps);
  EXPECT_EQ(matched.unmatched, 0u);
}

TEST(VelocityEstimator, APoseOlderThanTheRingFallsBackToTheCurrentEstimateAndIsCounted) {
  VelocityEstimator ve;
  for (int k = 0; k < 30; ++k) {
    VelocityInput in;
    in.x_m = 0.06f * static_cast<float>(k);  // 0.3 m/s, a pose each period
    in.stamp_ms = static_cast<uint32_t>(k * 200);
    in.stamped = true;
    in.pose_age_ms = 200u * (VelocityEstimator::kHistoryPeriods + 2u);  // beyond the ring
    in.attitude_valid = true;
    ve.update(in, kControlDt_s);
  }
  // Each usable pose was counted, and the pull still worked (against the current estimate).
  EXPECT_GE(ve.unmatched_poses(), 25u);
  EXPECT_NEAR(ve.vx_mps(), 0.3f, 0.05f);
}

TEST(PidAxis, HoldingTheIntegralKeepsItWhereItIs) {
  control::PidAxis pid(control::PidAxisParams{0.5f, 0.5f, 0.0f, 0.0f, -1.0f, 1.0f});
  pid.step(1.0f, 0.0f, 0.2f);
  const float stored = pid.integral();
  ASSERT_GT(stored, 0.0f);
  const float u = pid.step_holding_integral(0.4f, 0.0f, 0.2f);
  EXPECT_FLOAT_EQ(pid.integral(), stored);
  EXPECT_FLOAT_EQ(u, 0.5f * 0.4f + stored);
}

// Cruise at 0.3 m/s along x with x unmeasured: the setpoint is the (standing) SLAM x plus the
// speed feed-forward, as the wall follower gives it. Returns the true speed's largest value
// after the first 10 s and the smallest, and the largest |u_x|.
struct Cruise {
  double max_speed_mps = 0.0;
  double min_speed_mps = 1e9;
  double max_stick = 0.0;
};

Cruise cruise_unmeasured(bool tell_unmeasured) {
  Ar100bTestModel model;
  model.state().z_m = 1.0;
  control::FlightController fc;
  Cruise c;
  control::Sticks u = fc.hover_sticks();
  for (int k = 0; k < 300; ++k) {  // 60 s
    control::Measurement m = model.measure();
    m.x_m = 0.0f;  // the SLAM's prediction: it has not seen the motion
    m.x_measured = !tell_unmeasured;
    m.attitude_valid = true;
    m.pitch_rad = static_cast<float>(model.state().pitch_cmd);
    m.roll_rad = static_cast<float>(-model.state().roll_cmd);
    control::Setpoint sp;
    sp.x_m = m.x_m;
    sp.vx_mps = 0.3f;
    sp.z_m = 1.0f;
    u = fc.step(sp, m, kControlDt_s);
    for (int i = 0; i < kPhysicsStepsPerPeriod; ++i) model.step(u, kPhysicsDt_s);
    if (k >= 50) {
      c.max_speed_mps = std::max(c.max_speed_mps, model.state().vx_mps);
      c.min_speed_mps = std::min(c.min_speed_mps, model.state().vx_mps);
    }
    c.max_stick = std::max(c.max_stick, static_cast<double>(std::fabs(u.u_x)));
  }
  return c;
}

TEST(DeadReckoningCascade, CruisesAtTheSetSpeedAlongAnUnmeasuredAxis) {
  const Cruise c = cruise_unmeasured(true);
  std::printf("[figures] unmeasured x, 0.3 m/s set: speed %.3f..%.3f m/s, |u_x| <= %.3f\n", c.min_speed_mps,
              c.max_speed_mps, c.max_stick);
  EXPECT_GT(c.min_speed_mps, 0.25);
  EXPECT_LT(c.max_speed_mps, 0.35);
  EXPECT_LE(c.max_stick, control::HorizontalCascadeParams{}.dead_reckoning_max_stick + 1e-6);
}

TEST(DeadReckoningCascade, TakenAsMeasuredTheStandingPositionWindsTheLoopUp) {
  // What the hall did before (17.6 s, 1.08 m/s into the wall): the same flight with the
  // standing x taken for a measurement.
  const Cruise c = cruise_unmeasured(false);
  std::printf("[figures] standing x taken as measured: speed up to %.3f m/s\n", c.max_speed_mps);
  EXPECT_GT(c.max_speed_mps, 1.0);
}

}  // namespace
}  // namespace icam::testing
