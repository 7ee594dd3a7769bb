// The heading estimator with a prediction from the vehicle's own motion
// (PredictionSource::kVehicleMotion): a non-orthogonal wall alone in view must not capture
// the heading (the hall's 25 degree wall during a turn on the spot), while a prediction
// that really has drifted is still pulled back to the walls once the drift bound reaches
// them and the far peak has persisted.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "target/heading/heading_estimator.h"
#include "target/heading/param_check.h"
#include "tests/target/slam/sim_world.h"

namespace icam::heading {
namespace {

using icam::slam::test::make_scan;
using icam::slam::test::ScanSpec;
using icam::slam::test::SimScan;
using icam::slam::test::World;

constexpr double kDeg = 3.14159265358979 / 180.0;
constexpr uint32_t kScanPeriodMs = 200;  // 5 Hz, the SLAM board's scan rate

// One long wall 25 degrees off the world's y axis, 1.5 m to the vehicle's left when it flies
// along it at -65 degrees (the hall's cut corner), and nothing else within the laser's reach.
World slanted_wall_world() {
  World w;
  const double a = -65.0 * kDeg;
  const double ox = -1.5 * std::sin(a), oy = 1.5 * std::cos(a);  // 1.5 m to the left
  w.add(ox - 4.0 * std::cos(a), oy - 4.0 * std::sin(a), ox + 20.0 * std::cos(a), oy + 20.0 * std::sin(a));
  return w;
}

World room_world() {
  World w;
  w.add_box(-4.0, -3.0, 5.0, 3.5);
  return w;
}

// 45 s along the slanted wall, swinging a few degrees about -65 deg as the yaw loop does.
struct SlantedRun {
  int valid = 0;
  double max_error_deg = 0.0;
};
SlantedRun fly_along_slanted_wall(PredictionSource source) {
  std::mt19937 rng(31);
  ScanSpec spec = ScanSpec::urg04lx();
  spec.range_max_mm = 5600;
  spec.noise_sigma_m = 0.02;
  const World w = slanted_wall_world();
  StandaloneHeadingEstimator<> est;
  auto yaw_at = [](int k) { return (-65.0 + 3.0 * std::sin(0.1 * k)) * kDeg; };
  est.reset(static_cast<float>(yaw_at(0)));
  SlantedRun run;
  for (int k = 0; k < 225; ++k) {
    SimScan s;
    make_scan(w, 0.3 * 0.2 * k * std::cos(-65.0 * kDeg), 0.3 * 0.2 * k * std::sin(-65.0 * kDeg), yaw_at(k),
              spec, rng, static_cast<uint32_t>(k) * kScanPeriodMs, s);
    // The vehicle's own yaw change, exact: the previous estimate plus the true turn.
    const float predicted = est.yaw_rad() + static_cast<float>(k > 0 ? yaw_at(k) - yaw_at(k - 1) : 0.0);
    const HeadingResult r = est.update(s.scan, predicted, source);
    if (r.valid) ++run.valid;
    run.max_error_deg = std::max(run.max_error_deg, std::fabs(r.yaw_rad - yaw_at(k)) / kDeg);
  }
  return run;
}

TEST(HeadingPrediction, SlantedWallAloneDoesNotCaptureAVehicleMotionPrediction) {
  const SlantedRun motion = fly_along_slanted_wall(PredictionSource::kVehicleMotion);
  std::printf("25 deg wall alone, vehicle-motion prediction: %d valid, max error %.2f deg\n",
              motion.valid, motion.max_error_deg);
  EXPECT_EQ(motion.valid, 0);
  EXPECT_LT(motion.max_error_deg, 0.01);
}

TEST(HeadingPrediction, SlantedWallAloneCapturesAContinuityPrediction) {
  // The same flight with only the previous heading as the prediction: the wide search takes
  // the 25 deg wall for an axis (what the hall did before the motion source existed).
  const SlantedRun continuity = fly_along_slanted_wall(PredictionSource::kContinuity);
  std::printf("25 deg wall alone, continuity prediction: %d valid, max error %.2f deg\n",
              continuity.valid, continuity.max_error_deg);
  EXPECT_GT(continuity.valid, 200);
  EXPECT_NEAR(continuity.max_error_deg, 25.0, 4.0);
}

TEST(HeadingPrediction, DriftedPredictionReturnsToTheWallsAfterTheDriftBoundAndConfirmation) {
  // The room's walls in view all along, the vehicle still at yaw 0; at 1 s the IMU's yaw jumps
  // by 15 deg (less than a turn's rate bound, so it enters the prediction). The walls are then
  // 15 deg off the prediction: held until the drift bound reaches 15 deg
  // (track_window 10 deg + 0.2 deg/s x 25 s), then taken after far_peak_confirm_scans scans.
  const HeadingParams params;
  std::mt19937 rng(32);
  ScanSpec spec;
  spec.noise_sigma_m = 0.02;
  StandaloneHeadingEstimator<> est(params);
  est.reset(0.0f);
  const double jump_deg = 15.0;
  const double bound_s = (jump_deg * kDeg - params.track_window_rad) / params.motion_drift_rate_rps;
  int first_valid_after_jump = -1;
  uint8_t held_before = 0;
  for (int k = 0; k < 200; ++k) {
    SimScan s;
    make_scan(room_world(), 0.5, 0.2, 0.0, spec, rng, static_cast<uint32_t>(k) * kScanPeriodMs, s);
    const float predicted = est.yaw_rad() + static_cast<float>(k == 5 ? jump_deg * kDeg : 0.0);
    const HeadingResult r = est.update(s.scan, predicted, PredictionSource::kVehicleMotion);
    if (k < 5) {
      ASSERT_TRUE(r.valid) << k;
      continue;
    }
    if (!r.valid) {
      EXPECT_FLOAT_EQ(r.yaw_rad, predicted) << "the prediction is kept, scan " << k;
      EXPECT_NEAR(r.yaw_rad / kDeg, jump_deg, 0.5) << k;
      held_before = r.far_peak_held ? r.far_peak_scans : 0;
      continue;
    }
    first_valid_after_jump = k;
    EXPECT_NEAR(r.yaw_rad / kDeg, 0.0, 0.5);
    break;
  }
  ASSERT_GT(first_valid_after_jump, 0);
  const double t_s = (first_valid_after_jump - 4) * kScanPeriodMs * 0.001;  // since the last measurement
  std::printf("15 deg jump: back on the walls %.1f s after the last measurement (bound %.1f s)\n", t_s, bound_s);
  EXPECT_GE(t_s, bound_s);
  EXPECT_LE(t_s, bound_s + (params.far_peak_confirm_scans + 1) * kScanPeriodMs * 0.001);
  // It was held on the scans before, counting up to the confirmation.
  EXPECT_EQ(held_before, params.far_peak_confirm_scans - 1);
}

TEST(HeadingPrediction, NearPeakIsTakenAtOnceWithAVehicleMotionPrediction) {
  // 6 degrees off the prediction (inside track_window_rad): the walls are measured at once.
  std::mt19937 rng(33);
  ScanSpec spec;
  SimScan s;
  make_scan(room_world(), 0.0, 0.0, 20.0 * kDeg, spec, rng, 0, s);
  StandaloneHeadingEstimator<> est;
  est.reset(static_cast<float>(14.0 * kDeg));
  const HeadingResult r = est.update(s.scan, static_cast<float>(14.0 * kDeg), PredictionSource::kVehicleMotion);
  ASSERT_TRUE(r.valid);
  EXPECT_FALSE(r.far_peak_held);
  EXPECT_NEAR(r.yaw_rad / kDeg, 20.0, 0.5);
}

// The hall's north-east corner: the north wall (y = 1.5) and the wall cut 25 degrees off the
// y axis from (17, 1.5) to (22, -9.223), nothing else (the east wall is out of reach).
World hall_corner_world() {
  World w;
  w.add(-2.0, 1.5, 17.0, 1.5);
  w.add(17.0, 1.5, 22.0, -9.223);
  return w;
}

struct CornerRun {
  double max_error_deg = 0.0;  // over the stretch along the slanted wall alone
  int slanted_readings = 0;    // scans of that stretch measured from the learned wall
  int stretch_scans = 0;
  uint8_t learned = 0;
  double learned_offset_deg = 0.0;
};

// Along the north wall with the slanted wall coming into view (its direction is learned),
// a turn on the spot to -65 deg, then 9 m along the slanted wall alone, 1.5 m from it. The
// prediction is the previous heading plus the true turn plus a compass error of 2 deg per
// scan (the hall's IMU wanders about 3 deg per scan indoors).
CornerRun fly_hall_corner(const HeadingParams& params) {
  std::mt19937 rng(34);
  std::normal_distribution<double> imu_error_deg(0.0, 2.0);
  ScanSpec spec = ScanSpec::urg04lx();
  spec.range_max_mm = 5600;
  spec.noise_sigma_m = 0.02;
  const World w = hall_corner_world();
  const double ux = std::cos(-65.0 * kDeg), uy = std::sin(-65.0 * kDeg);  // along the cut
  const double nx = -uy, ny = ux;                                           // its left normal
  auto on_cut = [&](double s, double& x, double& y) {
    x = 17.0 + s * ux - 1.5 * nx;
    y = 1.5 + s * uy - 1.5 * ny;
  };
  double x0, y0;
  on_cut(2.0, x0, y0);
  auto pose = [&](int k, double& x, double& y, double& yaw) {
    if (k < 100) {  // along the north wall towards the corner
      x = 9.0 + (x0 - 9.0) * k / 100.0;
      y = y0;
      yaw = 0.0;
    } else if (k < 120) {  // the turn on the spot
      x = x0;
      y = y0;
      yaw = -65.0 * kDeg * (k - 99) / 20.0;
    } else {  // along the cut
      on_cut(2.0 + 0.09 * (k - 119), x, y);
      yaw = -65.0 * kDeg;
    }
  };
  StandaloneHeadingEstimator<> est(params);
  double x, y, yaw, yaw_prev = 0.0;
  pose(0, x, y, yaw);
  est.reset(static_cast<float>(yaw));
  CornerRun run;
  for (int k = 0; k < 220; ++k) {
    pose(k, x, y, yaw);
    SimScan s;
    make_scan(w, x, y, yaw, spec, rng, static_cast<uint32_t>(k) * kScanPeriodMs, s);
    const double turn = k > 0 ? yaw - yaw_prev + imu_error_deg(rng) * kDeg : 0.0;
    yaw_prev = yaw;
    const HeadingResult r = est.update(s.scan, est.yaw_rad() + static_cast<float>(turn),
                                       PredictionSource::kVehicleMotion);
    if (k >= 120) {
      ++run.stretch_scans;
      if (r.valid && r.from_slanted_wall) ++run.slanted_readings;
      run.max_error_deg = std::max(run.max_error_deg, std::fabs(r.yaw_rad - yaw) / kDeg);
    }
  }
  run.learned = est.slanted_direction_count();
  if (run.learned > 0) run.learned_offset_deg = est.slanted_directions()[0].offset_rad / kDeg;
  return run;
}

TEST(HeadingPrediction, LearnedSlantedWallHoldsTheHeadingWhenItAloneIsInView) {
  const CornerRun run = fly_hall_corner(HeadingParams{});
  std::printf("hall corner, slanted wall learned at %.2f deg: %d of %d scans read from it, max error %.2f deg\n",
              run.learned_offset_deg, run.slanted_readings, run.stretch_scans, run.max_error_deg);
  ASSERT_EQ(run.learned, 1);
  // The cut's direction -65 deg votes for a yaw 65 deg past the axes' (folded).
  EXPECT_NEAR(run.learned_offset_deg, 65.0, 0.3);
  EXPECT_GE(run.slanted_readings, run.stretch_scans * 9 / 10);
  EXPECT_LT(run.max_error_deg, 1.0);
}

TEST(HeadingPrediction, WithoutTheLearnedWallTheCompassErrorAccumulates) {
  HeadingParams params;
  params.learn_slanted_walls = false;
  const CornerRun run = fly_hall_corner(params);
  std::printf("hall corner, no slanted walls learned: max error %.2f deg\n", run.max_error_deg);
  EXPECT_EQ(run.learned, 0);
  EXPECT_EQ(run.slanted_readings, 0);
  EXPECT_GT(run.max_error_deg, 5.0);
}

TEST(HeadingPrediction, ParameterRangesAreChecked) {
  HeadingParams p;
  EXPECT_TRUE(check(p).ok());
  p.motion_drift_rate_rps = icam::slam::deg_to_rad(2.0f);
  EXPECT_FALSE(check(p).ok());
  p = HeadingParams{};
  p.far_peak_confirm_scans = 0;
  EXPECT_FALSE(check(p).ok());
  p = HeadingParams{};
  p.far_peak_agreement_rad = icam::slam::deg_to_rad(10.0f);
  EXPECT_FALSE(check(p).ok());
  p = HeadingParams{};
  p.track_window_rad = icam::slam::deg_to_rad(40.0f);  // + 10 deg: no wall can lie beyond both
  EXPECT_EQ(check(p).error, control::ParamError::kInconsistent);
  p.learn_slanted_walls = false;
  EXPECT_TRUE(check(p).ok());
  p = HeadingParams{};
  p.slanted_min_sightings = 1;
  EXPECT_FALSE(check(p).ok());
  p = HeadingParams{};
  p.slanted_track_window_rad = icam::slam::deg_to_rad(30.0f);
  EXPECT_FALSE(check(p).ok());
}

}  // namespace
}  // namespace icam::heading
