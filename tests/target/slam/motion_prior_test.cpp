// OrthoSlam::step with a motion prior (a wheeled robot's odometry): it predicts both axes,
// stands in for an axis the scan does not measure, and is corrected where the scan measures.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "target/slam/ortho_slam.h"
#include "tests/target/slam/sim_world.h"

namespace icam::slam {
namespace {

using test::make_scan;
using test::ScanSpec;
using test::SimScan;
using test::World;

constexpr uint32_t kPeriodMs = 200;

// Stop and go along x (a wheeled robot between doors): 0.5 m/s for 2 s, standing for 1 s.
// Neither internal prediction follows it (zero motion loses the motion, constant velocity
// overshoots every stop).
double stop_and_go_x(int k) {
  double x = 0.0;
  for (int j = 1; j <= k; ++j) x += (j % 15) < 10 ? 0.5 * kPeriodMs * 0.001 : 0.0;
  return x;
}

// A corridor longer than the reach: its walls measure y, nothing measures x.
World long_corridor() { return test::corridor_world(2.0, -50.0, 80.0); }

ScanSpec corridor_spec() {
  ScanSpec spec;
  spec.noise_sigma_m = 0.01;
  spec.range_max_mm = 10000;  // the corridor's ends are out of reach
  return spec;
}

// The final |x error| of a corridor flight (and that x was never measured); with_prior: the
// true displacement since the last step is passed in.
double corridor_x_error(bool with_prior, Prediction prediction, int steps) {
  const World w = long_corridor();
  const ScanSpec spec = corridor_spec();
  std::mt19937 rng(51);
  SlamParams p;
  p.prediction = prediction;
  StandaloneOrthoSlam<> slam(p);
  slam.reset(Pose2{});
  double x_prev = 0.0, y_prev = 0.0, max_err = 0.0;
  for (int k = 0; k <= steps; ++k) {
    const uint32_t t_ms = static_cast<uint32_t>(k) * kPeriodMs;
    const double x = stop_and_go_x(k);
    const double y = 0.4 * std::sin(0.05 * k);
    SimScan s;
    make_scan(w, x, y, 0.0, spec, rng, t_ms, s);
    const StepResult r =
        with_prior ? slam.step(s.scan, 0.0f, t_ms, k % 5 == 0,
                               MotionPrior{static_cast<float>(x - x_prev), static_cast<float>(y - y_prev)})
                   : slam.step(s.scan, 0.0f, t_ms, k % 5 == 0);
    x_prev = x;
    y_prev = y;
    if (k == 0) continue;
    EXPECT_EQ(r.prior_used, with_prior) << k;
    EXPECT_FALSE(r.x_constrained) << k;
    EXPECT_TRUE(r.y_constrained) << k;
    EXPECT_NEAR(r.pose.y_m, y, 0.015) << k;  // the measured axis, prior or not
    max_err = std::max(max_err, std::fabs(r.pose.x_m - x));
  }
  return max_err;
}

TEST(SlamMotionPrior, CorridorWithoutMeasurementAlongItKeepsXWithTheKnownPrior) {
  constexpr int kSteps = 150;  // 30 s, 10 m of stop and go
  ASSERT_NEAR(stop_and_go_x(kSteps), 10.0, 1e-9);
  // With the prior x is the sum of the priors: exact up to float rounding.
  EXPECT_LT(corridor_x_error(true, Prediction::kZeroMotion, kSteps), 1e-3);
  EXPECT_LT(corridor_x_error(true, Prediction::kConstantVelocity, kSteps), 1e-3);
  // Without it x is lost: zero motion stays at the start (nothing ever measured x, so the
  // constant-velocity prediction has no velocity to carry either).
  EXPECT_GT(corridor_x_error(false, Prediction::kZeroMotion, kSteps), 9.9);
  EXPECT_GT(corridor_x_error(false, Prediction::kConstantVelocity, kSteps), 9.9);
}

// A room whose walls measure both axes; the prior is wrong by a bias per step.
struct RoomRun {
  double max_err_m = 0.0;
  int steps_constrained_both = 0;
  int steps = 0;
};

RoomRun room_with_biased_prior(float bias_x_m, float bias_y_m, float error_per_m) {
  World w;
  w.add_box(-3.0, -3.0, 9.0, 3.0);
  ScanSpec spec;  // UTM-30LX: 270 deg, 30 m
  spec.noise_sigma_m = 0.01;
  std::mt19937 rng(52);
  SlamParams p;
  p.motion_prior_error_per_m = error_per_m;
  StandaloneOrthoSlam<> slam(p);
  slam.reset(Pose2{});
  RoomRun out;
  double x_prev = 0.0, y_prev = 0.0;
  for (int k = 0; k <= 75; ++k) {
    const uint32_t t_ms = static_cast<uint32_t>(k) * kPeriodMs;
    const double x = stop_and_go_x(k);
    const double y = 0.5 * std::sin(0.08 * k);
    SimScan s;
    make_scan(w, x, y, 0.0, spec, rng, t_ms, s);
    const MotionPrior prior{static_cast<float>(x - x_prev) + bias_x_m, static_cast<float>(y - y_prev) + bias_y_m};
    const StepResult r = slam.step(s.scan, 0.0f, t_ms, k % 5 == 0, prior);
    x_prev = x;
    y_prev = y;
    if (k == 0) continue;
    ++out.steps;
    if (r.x_constrained && r.y_constrained) ++out.steps_constrained_both;
    out.max_err_m = std::max({out.max_err_m, std::fabs(r.pose.x_m - x), std::fabs(r.pose.y_m - y)});
  }
  return out;
}

TEST(SlamMotionPrior, ABiasedPriorIsCorrectedWhereTheScanMeasures) {
  // 0.15 m and -0.1 m of error every step (37 % of the largest true step): summed, the prior
  // alone would be 11 m and 7.5 m off after 75 steps. Inside the search (0.2 m margin + 20 %
  // of the prior's move) the walls put the pose back every step.
  const RoomRun r = room_with_biased_prior(0.15f, -0.10f, 0.2f);
  EXPECT_EQ(r.steps_constrained_both, r.steps);
  EXPECT_LT(r.max_err_m, 0.02);
  // The same run with a correct prior, for scale: the bias costs nothing.
  EXPECT_LT(room_with_biased_prior(0.0f, 0.0f, 0.2f).max_err_m, 0.02);
}

TEST(SlamMotionPrior, APriorErrorBeyondItsBoundIsNotCorrected) {
  // The search is centred on the prior: an error larger than margin + share of the move is
  // outside it (the prior is trusted that far). 0.6 m per step with a 0.05 m/m error share:
  // the true position is out of reach, the walls cannot pull the pose back. This is what
  // motion_prior_error_per_m is for.
  const RoomRun r = room_with_biased_prior(0.6f, 0.0f, 0.05f);
  EXPECT_GT(r.max_err_m, 0.5);
}

TEST(SlamMotionPrior, FirstStepIsTheStartAndANonFinitePriorFallsBackToTheOwnPrediction) {
  const World w = long_corridor();
  const ScanSpec spec = corridor_spec();
  std::mt19937 rng(53);
  SlamParams p;
  p.prediction = Prediction::kZeroMotion;
  StandaloneOrthoSlam<> slam(p);
  slam.reset(Pose2{1.0f, 0.0f, 0.0f});
  SimScan s0;
  make_scan(w, 1.0, 0.0, 0.0, spec, rng, 0, s0);
  // The first step after reset is at the start pose: the prior is not applied.
  StepResult r = slam.step(s0.scan, 0.0f, 0, true, MotionPrior{5.0f, 0.0f});
  EXPECT_FALSE(r.prior_used);
  EXPECT_FLOAT_EQ(r.pose.x_m, 1.0f);
  SimScan s1;
  make_scan(w, 1.1, 0.0, 0.0, spec, rng, kPeriodMs, s1);
  r = slam.step(s1.scan, 0.0f, kPeriodMs, false, MotionPrior{std::numeric_limits<float>::quiet_NaN(), 0.0f});
  EXPECT_TRUE(r.prior_rejected);
  EXPECT_FALSE(r.prior_used);
  EXPECT_FLOAT_EQ(r.pose.x_m, 1.0f);  // zero motion: x unmeasured keeps the last position
  EXPECT_TRUE(std::isfinite(r.pose.y_m));
  SimScan s2;
  make_scan(w, 1.2, 0.0, 0.0, spec, rng, 2 * kPeriodMs, s2);
  r = slam.step(s2.scan, 0.0f, 2 * kPeriodMs, false, MotionPrior{0.2f, 0.0f});
  EXPECT_TRUE(r.prior_used);
  EXPECT_FALSE(r.prior_rejected);
  EXPECT_FLOAT_EQ(r.pose.x_m, 1.2f);
}

}  // namespace
}  // namespace icam::slam
