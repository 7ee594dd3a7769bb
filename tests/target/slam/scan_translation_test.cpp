// Laser odometry from consecutive scans (target/slam scan_translation.h) and its use as
// OrthoSlam's motion prior per axis: a corridor whose door recesses are too short for the
// map's lines still measures the motion along it; a featureless corridor does not, and the
// tracker says so instead of inventing motion.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "target/slam/ortho_slam.h"
#include "target/slam/scan_translation.h"
#include "tests/target/slam/sim_world.h"

namespace icam::slam {
namespace {

using test::make_scan;
using test::ScanSpec;
using test::SimScan;
using test::World;

constexpr uint32_t kPeriodMs = 250;

// Walls at y = +-1.5 m; on each side a door recess 0.9 m wide and 0.4 m deep every 3 m
// (alternating sides): the jambs are 0.4 m long, below the map lines' minimum (0.5 m on the
// real logs) and seen by a few beams each, too few for a line of 6 points, but they
// are surfaces across x.
World corridor_with_recesses() {
  World w;
  const double half = 1.5, depth = 0.4, door = 0.9;
  for (int side = -1; side <= 1; side += 2) {
    const double y = side * half, back = side * (half + depth);
    double x = -30.0;
    for (int k = 0; x < 60.0; ++k) {
      const double door_at = -30.0 + 3.0 * k + (side > 0 ? 1.5 : 0.0);
      w.add(x, y, door_at, y);
      w.add(door_at, y, door_at, back);
      w.add(door_at, back, door_at + door, back);
      w.add(door_at + door, back, door_at + door, y);
      x = door_at + door;
    }
  }
  return w;
}

World featureless_corridor() { return test::corridor_world(1.5, -50.0, 80.0); }

ScanSpec sick_8m() {
  ScanSpec spec = ScanSpec::sick180();  // 181 beams over 180 deg, 8 m
  spec.noise_sigma_m = 0.01;
  return spec;
}

// Speed profile along x: 0.6 m/s, a stop, then 0.9 m/s [m] at step k.
double x_at(int k) {
  double x = 0.0;
  for (int j = 1; j <= k; ++j) x += (j < 20 ? 0.6 : j < 28 ? 0.0 : 0.9) * kPeriodMs * 1e-3;
  return x;
}

TEST(ScanTranslation, CorridorWithRecessesMeasuresTheMoveAlongIt) {
  const World w = corridor_with_recesses();
  std::mt19937 rng(21);
  StandaloneScanTranslationTracker<> t;
  int measured_x = 0;
  for (int k = 0; k <= 50; ++k) {
    const double y = 0.3 * std::sin(0.1 * k);
    SimScan s;
    make_scan(w, x_at(k), y, 0.0, sick_8m(), rng, static_cast<uint32_t>(k) * kPeriodMs, s);
    const ScanTranslation m = t.measure(s.scan, 0.0f, static_cast<uint32_t>(k) * kPeriodMs);
    if (k == 0) {
      EXPECT_FALSE(m.x.valid);  // nothing to compare with
      EXPECT_FALSE(m.y.valid);
      continue;
    }
    const double dx = x_at(k) - x_at(k - 1), dy = y - 0.3 * std::sin(0.1 * (k - 1));
    if (m.x.valid) {
      ++measured_x;
      EXPECT_NEAR(m.x.move_m, dx, 0.02) << k;
    }
    ASSERT_TRUE(m.y.valid) << k;  // the side walls face y
    EXPECT_NEAR(m.y.move_m, dy, 0.02) << k;
  }
  EXPECT_GE(measured_x, 45);
}

TEST(ScanTranslation, FeaturelessCorridorDoesNotMeasureTheMoveAlongIt) {
  const World w = featureless_corridor();
  std::mt19937 rng(22);
  StandaloneScanTranslationTracker<> t;
  for (int k = 0; k <= 30; ++k) {
    SimScan s;
    make_scan(w, x_at(k), 0.0, 0.0, sick_8m(), rng, static_cast<uint32_t>(k) * kPeriodMs, s);
    const ScanTranslation m = t.measure(s.scan, 0.0f, static_cast<uint32_t>(k) * kPeriodMs);
    EXPECT_FALSE(m.x.valid) << k << " moved " << m.x.move_m;
    if (k > 0) {
      EXPECT_TRUE(m.y.valid) << k;
    }
  }
}

TEST(ScanTranslation, ResetAndAnUnplaceableScanForgetThePreviousScan) {
  const World w = corridor_with_recesses();
  std::mt19937 rng(23);
  StandaloneScanTranslationTracker<> t;
  SimScan a, b;
  make_scan(w, 0.0, 0.0, 0.0, sick_8m(), rng, 0, a);
  make_scan(w, 0.1, 0.0, 0.0, sick_8m(), rng, kPeriodMs, b);
  (void)t.measure(a.scan, 0.0f, 0);
  EXPECT_TRUE(t.measure(b.scan, 0.0f, kPeriodMs).y.valid);
  t.reset();
  EXPECT_FALSE(t.measure(a.scan, 0.0f, 2 * kPeriodMs).y.valid);
  EXPECT_FALSE(t.measure(b.scan, std::numeric_limits<float>::quiet_NaN(), 3 * kPeriodMs).y.valid);
  EXPECT_FALSE(t.measure(a.scan, 0.0f, 4 * kPeriodMs).y.valid);  // the NaN scan was not kept
}

// A robot driving into a featureless corridor from one with recesses: the last measured
// velocity carries the axis along the corridor for coast_s, then the axis is unmeasured.
TEST(ScanTranslation, AnAxisJustMeasuredCoastsOnItsVelocityForCoastSeconds) {
  const World recesses = corridor_with_recesses();
  const World plain = featureless_corridor();
  std::mt19937 rng(26);
  ScanTranslationParams p;
  p.coast_s = 1.0f;
  StandaloneScanTranslationTracker<> t(p);
  constexpr double kSpeed_mps = 0.6;
  const double step_m = kSpeed_mps * kPeriodMs * 1e-3;  // 0.15 m a scan
  int k = 0;
  auto scan_at = [&](const World& w) {
    SimScan s;
    make_scan(w, step_m * k, 0.0, 0.0, sick_8m(), rng, static_cast<uint32_t>(k) * kPeriodMs, s);
    const ScanTranslation m = t.measure(s.scan, 0.0f, static_cast<uint32_t>(k) * kPeriodMs);
    ++k;
    return m;
  };
  for (int j = 0; j < 6; ++j) {
    const ScanTranslation m = scan_at(recesses);
    if (j == 0) continue;
    ASSERT_TRUE(m.x.valid) << j;
    EXPECT_FALSE(m.x.coasted) << j;
  }
  // Into the featureless corridor: no surface across x any more.
  for (int j = 1; j <= 8; ++j) {
    const ScanTranslation m = scan_at(plain);
    const bool within = j * kPeriodMs <= 1000;
    EXPECT_EQ(m.x.valid, within) << j;
    EXPECT_EQ(m.x.coasted, within) << j;
    if (within) {
      EXPECT_NEAR(m.x.move_m, step_m, 0.02) << j;  // the last measured velocity, not zero
    }
    EXPECT_TRUE(m.y.valid) << j;  // the side walls still measure y
    EXPECT_FALSE(m.y.coasted) << j;
  }
}

TEST(ScanTranslation, WithoutCoastingOrAfterResetAnUnmeasuredAxisStaysUnmeasured) {
  const World recesses = corridor_with_recesses();
  const World plain = featureless_corridor();
  for (const bool reset : {false, true}) {
    std::mt19937 rng(27);
    ScanTranslationParams p;
    p.coast_s = reset ? 2.0f : 0.0f;
    StandaloneScanTranslationTracker<> t(p);
    SimScan a, b, c, d;
    make_scan(recesses, 0.0, 0.0, 0.0, sick_8m(), rng, 0, a);
    make_scan(recesses, 0.15, 0.0, 0.0, sick_8m(), rng, kPeriodMs, b);
    (void)t.measure(a.scan, 0.0f, 0);
    ASSERT_TRUE(t.measure(b.scan, 0.0f, kPeriodMs).x.valid);
    if (reset) {
      t.reset();
      make_scan(plain, 0.3, 0.0, 0.0, sick_8m(), rng, 2 * kPeriodMs, c);
      (void)t.measure(c.scan, 0.0f, 2 * kPeriodMs);  // nothing to compare with
    }
    make_scan(plain, 0.45, 0.0, 0.0, sick_8m(), rng, 3 * kPeriodMs, d);
    const ScanTranslation m = t.measure(d.scan, 0.0f, 3 * kPeriodMs);
    EXPECT_FALSE(m.x.valid) << (reset ? "after reset" : "coast_s 0") << " moved " << m.x.move_m;
    EXPECT_FALSE(m.x.coasted);
  }
}

// Two scans 10 ms apart, 5 cm apart: within the search's margin, but no speed of the
// vehicle's. The velocity coasted on is bounded by max_speed_mps.
TEST(ScanTranslation, TheCoastedVelocityIsBoundedByTheMaximumSpeed) {
  const World recesses = corridor_with_recesses();
  const World plain = featureless_corridor();
  std::mt19937 rng(29);
  StandaloneScanTranslationTracker<> t;  // max_speed_mps 1, coast_s 2
  SimScan a, b, c;
  make_scan(recesses, 0.0, 0.0, 0.0, sick_8m(), rng, 0, a);
  make_scan(recesses, 0.05, 0.0, 0.0, sick_8m(), rng, 10, b);
  (void)t.measure(a.scan, 0.0f, 0);
  const ScanTranslation m = t.measure(b.scan, 0.0f, 10);
  ASSERT_TRUE(m.x.valid);
  EXPECT_NEAR(m.x.move_m, 0.05, 0.02);  // 5 m/s over 10 ms
  make_scan(plain, 0.3, 0.0, 0.0, sick_8m(), rng, 260, c);
  const ScanTranslation k = t.measure(c.scan, 0.0f, 260);
  ASSERT_TRUE(k.x.coasted);
  EXPECT_NEAR(k.x.move_m, t.params().max_speed_mps * 0.25f, 1e-4);  // not 5 m/s x 0.25 s
}

// A wall seen at a grazing angle: its far points lie at fixed bearings, too far apart for
// the neighbour test, so they count as isolated points for both axes and move with the
// vehicle. collinear_ratio recognises them as the wall they are (they then face only y).
TEST(ScanTranslation, CollinearGrazingPointsAreNotIsolated) {
  // A corridor 2 m wide, a short plate across x at x = 4 m: only the plate faces x.
  World w;
  w.add(-50.0, 1.0, 50.0, 1.0);
  w.add(-50.0, -1.0, 50.0, -1.0);
  w.add(4.0, -0.6, 4.0, 0.2);
  ScanSpec spec = sick_8m();
  spec.noise_sigma_m = 0.0;
  std::mt19937 rng(28);
  auto x_points = [&](float collinear_ratio) {
    ScanTranslationParams p;
    p.collinear_ratio = collinear_ratio;
    StandaloneScanTranslationTracker<> t(p);
    SimScan s;
    make_scan(w, 0.0, 0.0, 0.0, spec, rng, 0, s);
    (void)t.measure(s.scan, 0.0f, 0);
    make_scan(w, 0.1, 0.0, 0.0, spec, rng, kPeriodMs, s);
    return t.measure(s.scan, 0.0f, kPeriodMs).x.points;
  };
  const uint16_t without = x_points(0.0f);
  const uint16_t with = x_points(0.02f);
  // The plate: 0.8 m at 4 m, about 11 beams. The walls' points beyond ~4 m (2 beams more
  // than 0.6 m apart) whose neighbours on both sides are that far are isolated (those next
  // to the 8 m cut or the plate have a one-sided chord): 5 of them (measured), in line
  // with their neighbours.
  std::printf("points counted for x: %u without, %u with the collinearity test\n", without, with);
  EXPECT_GE(without, with + 4) << "the grazing walls' points counted for x";
  EXPECT_GE(with, 8u);
  EXPECT_LE(with, 16u);
}

// The SLAM along the corridor with recesses; with_tracker: the tracker's move is the prior.
double slam_x_error(bool with_tracker) {
  const World w = corridor_with_recesses();
  std::mt19937 rng(24);
  SlamParams p;
  p.prediction = Prediction::kZeroMotion;
  // rig/replay's real-log lines (real_log_options): the jambs are too short for them.
  p.line_min_length_m = 0.5f;
  p.line_min_points = 10;
  StandaloneOrthoSlam<> slam(p);
  StandaloneScanTranslationTracker<> t;
  slam.reset(Pose2{});
  double max_err = 0.0;
  for (int k = 0; k <= 50; ++k) {
    const uint32_t t_ms = static_cast<uint32_t>(k) * kPeriodMs;
    SimScan s;
    make_scan(w, x_at(k), 0.0, 0.0, sick_8m(), rng, t_ms, s);
    StepResult r;
    if (with_tracker) {
      const ScanTranslation m = t.measure(s.scan, 0.0f, t_ms);
      r = slam.step(s.scan, 0.0f, t_ms, k % 4 == 0, MotionPrior{m.x.move_m, m.y.move_m, m.x.valid, m.y.valid});
    } else {
      r = slam.step(s.scan, 0.0f, t_ms, k % 4 == 0);
    }
    max_err = std::max(max_err, std::fabs(r.pose.x_m - x_at(k)));
  }
  return max_err;
}

TEST(ScanTranslation, AsTheSlamsPriorItCarriesThePoseAlongTheCorridor) {
  ASSERT_NEAR(x_at(50), 0.6 * 19 * 0.25 + 0.9 * 23 * 0.25, 1e-9);  // 8.0 m
  // Without it the jambs are too short for the map's lines: x stays near the start.
  EXPECT_GT(slam_x_error(false), 5.0);
  EXPECT_LT(slam_x_error(true), 0.25);
}

TEST(SlamMotionPrior, AnAxisThePriorDidNotMeasureKeepsTheOwnPrediction) {
  const World w = featureless_corridor();
  std::mt19937 rng(25);
  SlamParams p;
  p.prediction = Prediction::kZeroMotion;
  StandaloneOrthoSlam<> slam(p);
  slam.reset(Pose2{});
  SimScan s0, s1, s2;
  make_scan(w, 0.0, 0.0, 0.0, sick_8m(), rng, 0, s0);
  (void)slam.step(s0.scan, 0.0f, 0, true);
  // x measured by the prior, y not (and y's value is ignored): y is the scan's.
  make_scan(w, 0.2, 0.1, 0.0, sick_8m(), rng, kPeriodMs, s1);
  StepResult r = slam.step(s1.scan, 0.0f, kPeriodMs, false,
                           MotionPrior{0.2f, std::numeric_limits<float>::quiet_NaN(), true, false});
  EXPECT_TRUE(r.prior_used);
  EXPECT_FALSE(r.prior_rejected);
  EXPECT_NEAR(r.pose.x_m, 0.2f, 1e-5);
  EXPECT_NEAR(r.pose.y_m, 0.1f, 0.02);
  // Neither axis measured by the prior: the step is the one without it (zero motion on x).
  make_scan(w, 0.4, 0.1, 0.0, sick_8m(), rng, 2 * kPeriodMs, s2);
  r = slam.step(s2.scan, 0.0f, 2 * kPeriodMs, false, MotionPrior{5.0f, 5.0f, false, false});
  EXPECT_FALSE(r.prior_used);
  EXPECT_NEAR(r.pose.x_m, 0.2f, 1e-5);
}

}  // namespace
}  // namespace icam::slam
