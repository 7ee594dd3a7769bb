// Step 6 of the SLAM: the motion estimate per axis, on a known displacement, with
// outliers, and in a corridor that constrains one axis only.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "target/slam/motion_estimate.h"
#include "target/slam/ortho_slam.h"
#include "tests/target/slam/sim_world.h"

namespace icam::slam {
namespace {

using test::make_scan;
using test::ScanSpec;
using test::SimScan;
using test::World;

MapLine map_line(Axis axis, float offset, float from, float to, uint16_t points = 100) {
  MapLine m;
  m.axis = axis;
  m.offset_m = offset;
  m.from_m = from;
  m.to_m = to;
  m.points = points;
  return m;
}

OrthoLine scan_line(Axis axis, float offset, float from, float to, uint16_t points = 50) {
  OrthoLine o;
  o.axis = axis;
  o.offset_m = offset;
  o.from_m = from;
  o.to_m = to;
  o.points = points;
  return o;
}

TEST(SlamMotion, AccumulationPointWinsOverOutliersAndImpossibleCandidates) {
  // Map: walls y = 2 and y = -2 (x lines), and a parallel shelf at y = 1.75.
  const MapLine map[] = {map_line(Axis::kX, 2.0f, -5, 5), map_line(Axis::kX, -2.0f, -5, 5),
                         map_line(Axis::kX, 1.75f, 0, 1)};
  // The vehicle is really at y = 0.12: the walls appear at 1.88 and -2.12.
  OrthoLines lines;
  ASSERT_TRUE(lines.push_back(scan_line(Axis::kX, 1.88f, -3, 3)));
  ASSERT_TRUE(lines.push_back(scan_line(Axis::kX, -2.12f, -3, 3)));
  // A short line the vehicle takes for the shelf, seen 0.18 m off (a chair): it votes 0.30.
  ASSERT_TRUE(lines.push_back(scan_line(Axis::kX, 1.45f, 0.2f, 0.7f)));
  AxisQuery q;
  q.line_axis = Axis::kX;
  q.last_across_m = 0.0f;
  q.predicted_across_m = 0.0f;
  q.predicted_along_m = 0.0f;
  q.bound_m = 0.4f;
  Candidates scratch;
  const AxisEstimate e = estimate_axis(q, lines, map, 3, SlamParams{}, scratch);
  ASSERT_TRUE(e.constrained);
  EXPECT_NEAR(e.position_m, 0.12f, 1e-4);
  EXPECT_EQ(e.matched_lines, 2);
  EXPECT_NEAR(e.support_m, 12.0f, 1e-3);
  // In reach of the bound (0.4 m): the two walls (0.12 each), the upper wall's line against
  // the shelf (-0.13) and the chair against the shelf (0.30); the chair against the wall
  // would be 0.55, impossible.
  EXPECT_EQ(e.candidates, 4);
}

TEST(SlamMotion, NoLineOfThatAxisKeepsThePrediction) {
  const MapLine map[] = {map_line(Axis::kY, 3.0f, -5, 5)};
  OrthoLines lines;
  ASSERT_TRUE(lines.push_back(scan_line(Axis::kX, 1.0f, -3, 3)));
  AxisQuery q;
  q.line_axis = Axis::kX;
  q.predicted_across_m = 0.37f;
  q.bound_m = 0.4f;
  Candidates scratch;
  const AxisEstimate e = estimate_axis(q, lines, map, 1, SlamParams{}, scratch);
  EXPECT_FALSE(e.constrained);
  EXPECT_EQ(e.position_m, 0.37f);
  EXPECT_EQ(e.candidates, 0);
}

TEST(SlamMotion, WeakSupportIsNotAMeasurement) {
  // Two parallel map lines 0.3 m apart (a wall and a shelf in front of it): the short line
  // fits either, 0.1 or 0.4 m from the prediction, and 0.3 m of support cannot choose.
  const MapLine map[] = {map_line(Axis::kX, 2.0f, -5, 5), map_line(Axis::kX, 2.3f, -5, 5)};
  OrthoLines lines;
  ASSERT_TRUE(lines.push_back(scan_line(Axis::kX, 1.9f, 0.0f, 0.3f)));  // 0.3 m < min_support_m
  AxisQuery q;
  q.line_axis = Axis::kX;
  q.predicted_across_m = 0.0f;
  q.bound_m = 0.4f;
  Candidates scratch;
  const AxisEstimate e = estimate_axis(q, lines, map, 2, SlamParams{}, scratch);
  EXPECT_FALSE(e.constrained);
  EXPECT_FALSE(e.unambiguous);
  EXPECT_EQ(e.position_m, 0.0f);
  EXPECT_EQ(e.candidates, 2);
}

TEST(SlamMotion, AShortLineWithoutARivalIsAMeasurement) {
  // The same 0.3 m line with the wall alone in the bound: a single possible position, so
  // min_support_unambiguous_m (0.3 m) suffices. The shelf 1 m away is beyond the bound.
  const MapLine map[] = {map_line(Axis::kX, 2.0f, -5, 5), map_line(Axis::kX, 3.0f, -5, 5)};
  OrthoLines lines;
  ASSERT_TRUE(lines.push_back(scan_line(Axis::kX, 1.9f, 0.0f, 0.3f)));
  AxisQuery q;
  q.line_axis = Axis::kX;
  q.predicted_across_m = 0.0f;
  q.bound_m = 0.4f;
  Candidates scratch;
  const AxisEstimate e = estimate_axis(q, lines, map, 2, SlamParams{}, scratch);
  EXPECT_TRUE(e.constrained);
  EXPECT_TRUE(e.unambiguous);
  EXPECT_NEAR(e.position_m, 0.1f, 1e-5);
  EXPECT_EQ(e.candidates, 1);
  // Shorter than min_support_unambiguous_m it is not.
  OrthoLines shorter;
  ASSERT_TRUE(shorter.push_back(scan_line(Axis::kX, 1.9f, 0.0f, 0.25f)));
  EXPECT_FALSE(estimate_axis(q, shorter, map, 2, SlamParams{}, scratch).constrained);
  // With the exception switched off (at min_support_m) neither is.
  SlamParams strict;
  strict.min_support_unambiguous_m = strict.min_support_m;
  EXPECT_FALSE(estimate_axis(q, lines, map, 2, strict, scratch).constrained);
}

// A room with a few features; the SLAM maps it from one pose, then sees it from a pose
// displaced by a known amount.
TEST(SlamMotion, KnownDisplacementIsRecoveredFromScans) {
  World w;
  w.add_box(-4.0, -3.0, 5.0, 3.5);
  w.add_box(1.0, 1.5, 1.6, 2.0);  // a cabinet
  std::mt19937 rng(31);
  ScanSpec spec;
  spec.noise_sigma_m = 0.01;
  StandaloneOrthoSlam<> slam;
  slam.reset(Pose2{0.0f, 0.0f, 0.0f});
  SimScan s0;
  make_scan(w, 0.0, 0.0, 0.0, spec, rng, 0, s0);
  slam.step(s0.scan, 0.0f, 0, true);
  ASSERT_GE(slam.map().size(), 4);
  // 0.2 s later the vehicle is at (0.13, -0.09), yaw 0.05 rad (the yaw is given).
  SimScan s1;
  make_scan(w, 0.13, -0.09, 0.05, spec, rng, 200, s1);
  const StepResult r = slam.step(s1.scan, 0.05f, 200, false);
  EXPECT_TRUE(r.x_constrained);
  EXPECT_TRUE(r.y_constrained);
  EXPECT_NEAR(r.pose.x_m, 0.13, 0.01);
  EXPECT_NEAR(r.pose.y_m, -0.09, 0.01);
  EXPECT_FLOAT_EQ(r.pose.yaw_rad, 0.05f);
  EXPECT_FALSE(r.map_updated);
}

TEST(SlamMotion, DisplacementBeyondTheSpeedBoundIsNotFollowed) {
  // 1.2 m in 0.2 s at max 1 m/s: no candidate is possible, the pose stays predicted.
  World w;
  w.add_box(-4.0, -3.0, 5.0, 3.5);
  std::mt19937 rng(32);
  ScanSpec spec;
  StandaloneOrthoSlam<> slam;
  slam.reset(Pose2{});
  SimScan s0;
  make_scan(w, 0.0, 0.0, 0.0, spec, rng, 0, s0);
  slam.step(s0.scan, 0.0f, 0, true);
  SimScan s1;
  make_scan(w, 1.2, 0.0, 0.0, spec, rng, 200, s1);
  const StepResult r = slam.step(s1.scan, 0.0f, 200, false);
  EXPECT_FALSE(r.x_constrained);
  EXPECT_TRUE(r.y_constrained);
  EXPECT_NEAR(r.pose.x_m, 0.0, 1e-6);
}

// A corridor longer than the sensor's reach: its walls (x lines) measure y, nothing
// measures x. x must follow the prediction exactly, not a weak peak.
void corridor_run(Prediction prediction) {
  World w;
  w.add(-50.0, -2.0, 50.0, -2.0);
  w.add(-50.0, 2.0, 50.0, 2.0);
  ScanSpec spec;
  spec.noise_sigma_m = 0.01;
  spec.range_max_mm = 10000;  // the ends 50 m away are out of reach
  std::mt19937 rng(33);
  SlamParams p;
  p.prediction = prediction;
  StandaloneOrthoSlam<> slam(p);
  slam.reset(Pose2{});
  const double v = 0.3;  // m/s along x, drifting in y
  double x = 0.0;
  int steps_x_unconstrained = 0;
  for (int k = 0; k <= 50; ++k) {
    const uint32_t t_ms = static_cast<uint32_t>(k * 200);
    x = v * k * 0.2;
    const double y = 0.3 * std::sin(0.1 * k);
    SimScan s;
    make_scan(w, x, y, 0.0, spec, rng, t_ms, s);
    const Pose2 before = slam.pose();
    const float vx_before = slam.velocity_x_mps();
    const StepResult r = slam.step(s.scan, 0.0f, t_ms, k % 5 == 0);
    if (k == 0) continue;
    EXPECT_TRUE(r.y_constrained) << k;
    EXPECT_NEAR(r.pose.y_m, y, 0.01) << k;
    EXPECT_FALSE(r.x_constrained) << k;
    if (!r.x_constrained) ++steps_x_unconstrained;
    // x is exactly the prediction.
    const float expected_x =
        prediction == Prediction::kConstantVelocity ? before.x_m + vx_before * 0.2f : before.x_m;
    EXPECT_FLOAT_EQ(r.pose.x_m, expected_x) << k;
  }
  EXPECT_EQ(steps_x_unconstrained, 50);
  // The map holds just the two walls, despite x not being measured, within the first
  // scan's extent (the sensor's 10 m reach: the prediction never moved, no velocity was ever
  // measured along x, so nothing stretched them past what the first scan saw).
  ASSERT_EQ(slam.map().size(), 2);
  for (const MapLine& l : slam.map()) {
    EXPECT_LT(l.to_m, 10.0f);
    EXPECT_GT(l.from_m, -10.0f);
  }
}

TEST(SlamMotion, WallsGrowWithThePredictionOnlyWhenAllowed) {
  // The featureless stretch of ConstantVelocityCarriesThroughTheFeaturelessStretch: the end
  // wall behind is lost after about 4 m, x is then dead reckoning up to 9 m.
  World w;
  w.add(-3.0, -2.0, 60.0, -2.0);
  w.add(-3.0, 2.0, 60.0, 2.0);
  w.add(-3.0, -2.0, -3.0, 2.0);
  ScanSpec spec;
  spec.first_rad = -3.14159265358979 * 0.999;
  spec.count = 360;
  spec.noise_sigma_m = 0.01;
  spec.range_max_mm = 6000;
  float far_end[2] = {0.0f, 0.0f};
  for (int allowed = 0; allowed < 2; ++allowed) {
    std::mt19937 rng(38);
    SlamParams p;
    p.extend_when_unmeasured = allowed == 1;
    StandaloneOrthoSlam<> slam(p);
    slam.reset(Pose2{});
    for (int k = 0; k <= 150; ++k) {
      SimScan s;
      make_scan(w, 0.3 * k * 0.2, 0.0, 0.0, spec, rng, static_cast<uint32_t>(k * 200), s);
      slam.step(s.scan, 0.0f, static_cast<uint32_t>(k * 200), k % 5 == 0);
    }
    for (const MapLine& l : slam.map()) {
      if (l.axis == Axis::kX) far_end[allowed] = std::max(far_end[allowed], l.to_m);
    }
  }
  // Allowed: the side walls reach 9 m + 5.66 m (6 m of reach at 2 m abeam). Not allowed:
  // they stop where x was last measured, some 4 m + 5.66 m.
  EXPECT_NEAR(far_end[1], 9.0 + std::sqrt(32.0), 0.3);
  EXPECT_LT(far_end[0], far_end[1] - 3.0);
  EXPECT_GT(far_end[0], 8.0);
}

TEST(SlamMotion, CorridorConstrainsOneAxisAndTheOtherKeepsZeroMotion) {
  corridor_run(Prediction::kZeroMotion);
}

TEST(SlamMotion, CorridorConstrainsOneAxisAndTheOtherKeepsConstantVelocity) {
  corridor_run(Prediction::kConstantVelocity);
}

TEST(SlamMotion, ConstantVelocityCarriesThroughTheFeaturelessStretch) {
  // A corridor with an end wall visible at first, then out of reach: the velocity learnt
  // while x was measured carries x on.
  World w;
  w.add(-3.0, -2.0, 60.0, -2.0);
  w.add(-3.0, 2.0, 60.0, 2.0);
  w.add(-3.0, -2.0, -3.0, 2.0);  // the start's end wall, behind the vehicle
  ScanSpec spec;
  spec.first_rad = -3.14159265358979 * 0.999;  // a full circle, so the wall behind is seen
  spec.count = 360;
  spec.noise_sigma_m = 0.01;
  spec.range_max_mm = 6000;
  std::mt19937 rng(34);
  StandaloneOrthoSlam<> slam;
  slam.reset(Pose2{});
  double x = 0.0;
  for (int k = 0; k <= 150; ++k) {
    x = 0.3 * k * 0.2;
    SimScan s;
    make_scan(w, x, 0.0, 0.0, spec, rng, static_cast<uint32_t>(k * 200), s);
    slam.step(s.scan, 0.0f, static_cast<uint32_t>(k * 200), k % 5 == 0);
  }
  // 9 m travelled, the end wall lost at about 3 m: x continued at the learnt 0.3 m/s.
  EXPECT_NEAR(slam.velocity_x_mps(), 0.3, 0.02);
  EXPECT_NEAR(slam.pose().x_m, x, 0.25);
}

}  // namespace
}  // namespace icam::slam

namespace icam::slam {
namespace {

TEST(SlamRobustness, EmptyScanAndBadYawKeepThePredictionAndTheMap) {
  World w;
  w.add_box(-4.0, -3.0, 5.0, 3.5);
  std::mt19937 rng(35);
  ScanSpec spec;
  SlamParams p;
  p.prediction = Prediction::kZeroMotion;
  StandaloneOrthoSlam<> slam(p);
  slam.reset(Pose2{1.0f, 2.0f, 0.0f});
  SimScan s0;
  make_scan(w, 1.0, 2.0, 0.0, spec, rng, 0, s0);
  slam.step(s0.scan, 0.0f, 0, true);
  const uint16_t lines = slam.map().size();
  ASSERT_GE(lines, 3);
  // All error codes.
  std::vector<uint16_t> errors(271, 3);
  Scan empty = s0.scan;
  empty.range_mm = errors.data();
  StepResult r = slam.step(empty, 0.0f, 200, true);
  EXPECT_EQ(r.valid_points, 0);
  EXPECT_EQ(r.dropped_points, 271);
  EXPECT_FALSE(r.x_constrained);
  EXPECT_FALSE(r.y_constrained);
  EXPECT_FLOAT_EQ(r.pose.x_m, 1.0f);
  EXPECT_FLOAT_EQ(r.pose.y_m, 2.0f);
  EXPECT_EQ(slam.map().size(), lines);
  // No ranges at all.
  Scan none;
  r = slam.step(none, 0.0f, 400, true);
  EXPECT_EQ(r.valid_points, 0);
  EXPECT_EQ(slam.map().size(), lines);
  // A NaN heading: the scan is not used, nothing turns into NaN.
  SimScan s1;
  make_scan(w, 1.0, 2.0, 0.0, spec, rng, 600, s1);
  r = slam.step(s1.scan, NAN, 600, true);
  EXPECT_TRUE(r.yaw_rejected);
  EXPECT_EQ(r.valid_points, 0);
  EXPECT_TRUE(std::isfinite(r.pose.x_m) && std::isfinite(r.pose.y_m) && std::isfinite(r.pose.yaw_rad));
  EXPECT_EQ(slam.map().size(), lines);
  for (const MapLine& l : slam.map()) EXPECT_TRUE(std::isfinite(l.offset_m));
  // And the next good scan is matched as before.
  SimScan s2;
  make_scan(w, 1.05, 2.0, 0.0, spec, rng, 800, s2);
  r = slam.step(s2.scan, 0.0f, 800, false);
  EXPECT_TRUE(r.x_constrained);
  EXPECT_NEAR(r.pose.x_m, 1.05f, 0.01f);
}

}  // namespace
}  // namespace icam::slam

namespace icam::slam {
namespace {

TEST(SlamRobustness, ClockJumpsDoNotTurnTheVelocityIntoALeap) {
  // A corridor (only y measured), vehicle moving at 0.3 m/s in x learnt at the start from
  // an end wall; then the clock jumps forward by an hour, and later backwards.
  World w;
  w.add(-3.0, -2.0, 60.0, -2.0);
  w.add(-3.0, 2.0, 60.0, 2.0);
  w.add(-3.0, -2.0, -3.0, 2.0);
  ScanSpec spec;
  spec.first_rad = -3.14159265358979 * 0.999;
  spec.count = 360;
  spec.range_max_mm = 6000;
  std::mt19937 rng(36);
  StandaloneOrthoSlam<> slam;
  slam.reset(Pose2{});
  for (int k = 0; k <= 10; ++k) {
    SimScan s;
    make_scan(w, 0.3 * k * 0.2, 0.0, 0.0, spec, rng, static_cast<uint32_t>(k * 200), s);
    slam.step(s.scan, 0.0f, static_cast<uint32_t>(k * 200), k % 5 == 0);
  }
  ASSERT_NEAR(slam.velocity_x_mps(), 0.3f, 0.03f);
  EXPECT_LE(std::fabs(slam.velocity_x_mps()), slam.params().max_speed_mps);
  const float x0 = slam.pose().x_m;
  const float v0 = slam.velocity_x_mps();
  // A scan from far down the corridor: the end wall out of reach, x is the prediction.
  SimScan s;
  make_scan(w, 20.0, 0.0, 0.0, spec, rng, 0, s);
  // One hour later: the prediction moves max_step_dt_s at the learnt speed, not an hour.
  StepResult r = slam.step(s.scan, 0.0f, 2000 + 3600u * 1000u, false);
  ASSERT_FALSE(r.x_constrained);
  EXPECT_NEAR(r.pose.x_m - x0, v0 * slam.params().max_step_dt_s, 1e-4);
  // Backwards: dt = 0, no motion predicted, the velocity unchanged.
  const float x1 = slam.pose().x_m;
  r = slam.step(s.scan, 0.0f, 1000, false);
  ASSERT_FALSE(r.x_constrained);
  EXPECT_FLOAT_EQ(r.pose.x_m, x1);
  EXPECT_FLOAT_EQ(slam.velocity_x_mps(), v0);
  EXPECT_TRUE(std::isfinite(r.pose.x_m));
}

}  // namespace
}  // namespace icam::slam
