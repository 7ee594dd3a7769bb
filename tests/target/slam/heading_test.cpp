// The heading estimator on simulated scans with known yaw: rooms and corridors, range noise
// of 10-30 mm, clutter, a non-orthogonal wall, the three scanner geometries, continuity
// across the 90 degree ambiguity and through full turns.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "target/heading/heading_estimator.h"
#include "target/slam/angles.h"
#include "tests/target/slam/sim_world.h"

namespace icam::heading {
namespace {

using icam::slam::test::make_scan;
using icam::slam::test::ScanSpec;
using icam::slam::test::SimScan;
using icam::slam::test::World;

constexpr double kDeg = 3.14159265358979 / 180.0;

World room_world() {
  World w;
  w.add_box(-4.0, -3.0, 5.0, 3.5);
  return w;
}

// Short segments at random angles: chairs, people, equipment.
void add_clutter(World& w, std::mt19937& rng, int count, double x0, double y0, double x1,
                 double y1) {
  std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1), ua(0.0, 3.14159),
      ul(0.15, 0.5);
  for (int i = 0; i < count; ++i) {
    const double cx = ux(rng), cy = uy(rng), a = ua(rng), l = ul(rng);
    w.add(cx - 0.5 * l * std::cos(a), cy - 0.5 * l * std::sin(a), cx + 0.5 * l * std::cos(a),
          cy + 0.5 * l * std::sin(a));
  }
}

struct Track {
  double rms_deg = 0.0;
  double max_deg = 0.0;
  int invalid = 0;
};

// Flies a path through the world with a yaw profile, one scan each step, and compares the
// estimate with the truth. The clutter-free centre keeps the vehicle out of the clutter.
template <typename PathFn>
Track track(const World& world, const ScanSpec& spec, uint32_t seed, int steps, PathFn path) {
  std::mt19937 rng(seed);
  StandaloneHeadingEstimator<> est;
  double x, y, yaw;
  path(0, x, y, yaw);
  est.reset(static_cast<float>(yaw));
  Track t;
  double sum2 = 0.0;
  for (int k = 0; k < steps; ++k) {
    path(k, x, y, yaw);
    SimScan s;
    make_scan(world, x, y, yaw, spec, rng, static_cast<uint32_t>(k * 200), s);
    const HeadingResult r = est.update(s.scan);
    if (!r.valid) ++t.invalid;
    const double err = (r.yaw_rad - yaw) / kDeg;
    sum2 += err * err;
    t.max_deg = std::max(t.max_deg, std::fabs(err));
  }
  t.rms_deg = std::sqrt(sum2 / steps);
  return t;
}

// A wandering path in the room's middle with yaw swinging +-40 degrees.
auto wander(int k, double& x, double& y, double& yaw) {
  const double t = k * 0.2;
  x = 0.5 + 1.5 * std::sin(0.21 * t);
  y = 0.2 + 1.0 * std::sin(0.13 * t + 1.0);
  yaw = 40.0 * kDeg * std::sin(0.17 * t) + 5.0 * kDeg * std::sin(1.3 * t);
}

TEST(Heading, RoomWithNoiseIsWithinHalfADegreeRms) {
  for (double sigma : {0.01, 0.02, 0.03}) {
    ScanSpec spec;
    spec.noise_sigma_m = sigma;
    const Track t = track(room_world(), spec, 11, 300, wander);
    RecordProperty("rms_deg_sigma_" + std::to_string(int(sigma * 1000)), std::to_string(t.rms_deg));
    std::printf("room sigma %.0f mm: rms %.3f deg, max %.3f deg, invalid %d\n", sigma * 1000,
                t.rms_deg, t.max_deg, t.invalid);
    EXPECT_LE(t.rms_deg, 0.5) << "sigma " << sigma;
    EXPECT_LE(t.max_deg, 1.5) << "sigma " << sigma;
    EXPECT_EQ(t.invalid, 0);
  }
}

TEST(Heading, ClutteredRoomIsWithinHalfADegreeRms) {
  std::mt19937 rng(5);
  World w = room_world();
  // Clutter along the walls, away from the path (the vehicle flies above most furniture).
  add_clutter(w, rng, 12, -3.8, -2.8, 4.8, -2.0);
  add_clutter(w, rng, 12, -3.8, 2.5, 4.8, 3.3);
  add_clutter(w, rng, 6, 3.4, -2.0, 4.8, 2.5);
  ScanSpec spec;
  spec.noise_sigma_m = 0.03;
  spec.dropout_probability = 0.05;
  const Track t = track(w, spec, 12, 300, wander);
  std::printf("cluttered room sigma 30 mm: rms %.3f deg, max %.3f deg, invalid %d\n", t.rms_deg,
              t.max_deg, t.invalid);
  EXPECT_LE(t.rms_deg, 0.5);
  EXPECT_LE(t.max_deg, 1.5);
  EXPECT_EQ(t.invalid, 0);
}

TEST(Heading, NonOrthogonalWallDoesNotPullTheHeading) {
  World w = room_world();
  // A 30 degree wall cutting the room's corner, 3.5 m long.
  w.add(2.0, 3.5, 5.0, 1.77);
  ScanSpec spec;
  spec.noise_sigma_m = 0.02;
  const Track t = track(w, spec, 13, 300, wander);
  std::printf("room with 30 deg wall: rms %.3f deg, max %.3f deg\n", t.rms_deg, t.max_deg);
  EXPECT_LE(t.rms_deg, 0.5);
  EXPECT_LE(t.max_deg, 1.5);
}

TEST(Heading, CorridorAtEachScannerGeometry) {
  World w;
  w.add(-30.0, -2.0, 30.0, -2.0);
  w.add(-30.0, 2.0, 30.0, 2.0);
  for (const ScanSpec& base : {ScanSpec::utm30lx(), ScanSpec::urg04lx(), ScanSpec::sick180()}) {
    ScanSpec spec = base;
    spec.noise_sigma_m = 0.02;
    const Track t = track(w, spec, 14, 200, [](int k, double& x, double& y, double& yaw) {
      x = -10.0 + 0.06 * k;
      y = 0.8 * std::sin(0.05 * k);
      yaw = 25.0 * kDeg * std::sin(0.04 * k);
    });
    std::printf("corridor %u beams: rms %.3f deg, max %.3f deg, invalid %d\n", spec.count,
                t.rms_deg, t.max_deg, t.invalid);
    EXPECT_LE(t.rms_deg, 0.5) << spec.count;
    EXPECT_EQ(t.invalid, 0) << spec.count;
  }
}

TEST(Heading, UnwrapsThroughTwoFullTurns) {
  ScanSpec spec;
  spec.noise_sigma_m = 0.02;
  // 6 degrees per scan (30 deg/s at 5 Hz), two full turns, ending at 720 degrees.
  const Track t = track(room_world(), spec, 15, 241, [](int k, double& x, double& y, double& yaw) {
    x = 0.3;
    y = -0.2;
    yaw = 6.0 * kDeg * k;
  });
  std::printf("two turns: rms %.3f deg, max %.3f deg\n", t.rms_deg, t.max_deg);
  EXPECT_LE(t.max_deg, 1.5);
}

TEST(Heading, FirstScanPicksTheSolutionNearestTheInitialHeading) {
  std::mt19937 rng(16);
  ScanSpec spec;
  SimScan s;
  // True yaw 100 deg; told 95 deg (the nearest of 10, 100, 190, 280 is 100).
  make_scan(room_world(), 0.0, 0.0, 100.0 * kDeg, spec, rng, 0, s);
  StandaloneHeadingEstimator<> est;
  est.reset(static_cast<float>(95.0 * kDeg));
  const HeadingResult r = est.update(s.scan);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.yaw_rad / kDeg, 100.0, 0.5);
  // Told -85 deg, the same walls give -80 deg: a frame turned by 180 degrees.
  est.reset(static_cast<float>(-85.0 * kDeg));
  EXPECT_NEAR(est.update(s.scan).yaw_rad / kDeg, -80.0, 0.5);
  EXPECT_GT(r.quality, 0.6f);
}

TEST(Heading, ScanWithoutWallsKeepsThePreviousHeading) {
  std::vector<uint16_t> ranges(271, 3);  // all error codes
  icam::slam::Scan scan;
  scan.range_mm = ranges.data();
  scan.count = 271;
  scan.angle_first_rad = static_cast<float>(-135 * kDeg);
  scan.angle_step_rad = static_cast<float>(kDeg);
  scan.range_min_mm = 20;
  scan.range_max_mm = 30000;
  StandaloneHeadingEstimator<> est;
  est.reset(0.3f);
  const HeadingResult r = est.update(scan);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.valid_points, 0);
  EXPECT_FLOAT_EQ(r.yaw_rad, 0.3f);
  EXPECT_FLOAT_EQ(est.yaw_rad(), 0.3f);
}

TEST(Heading, ScanLongerThanCapacityIsTruncatedAndReported) {
  std::vector<uint16_t> ranges(icam::slam::kFullScanPoints + 20, 2000);
  icam::slam::Scan scan;
  scan.range_mm = ranges.data();
  scan.count = static_cast<uint16_t>(ranges.size());
  scan.angle_first_rad = -2.0f;
  scan.angle_step_rad = 0.003f;
  scan.range_min_mm = 20;
  scan.range_max_mm = 30000;
  StandaloneHeadingEstimator<> est;
  est.reset(0.0f);
  const HeadingResult r = est.update(scan);
  EXPECT_TRUE(r.scan_truncated);
  EXPECT_EQ(r.valid_points, icam::slam::kFullScanPoints);
  // A smaller caller-owned buffer (the board's kind): cut at its capacity, nothing written
  // past it.
  struct Guarded {
    HeadingStorage<100> storage;
    icam::slam::Point2 after[4] = {{7.0f, 7.0f}, {7.0f, 7.0f}, {7.0f, 7.0f}, {7.0f, 7.0f}};
  } g;
  HeadingEstimator small(g.storage.scratch());
  small.reset(0.0f);
  const HeadingResult rs = small.update(scan);
  EXPECT_TRUE(rs.scan_truncated);
  EXPECT_EQ(rs.valid_points, 100);
  for (const auto& p : g.after) EXPECT_EQ(p.x_m, 7.0f);
}

TEST(Heading, SameResultWithTheBufferSharedWithAnotherUser) {
  // The board's way: one buffer, overwritten by another module between two updates; the
  // heading keeps nothing in it from one scan to the next.
  std::vector<uint16_t> ranges(271);
  for (size_t i = 0; i < ranges.size(); ++i) {
    const double a = -2.356 + 0.01745 * static_cast<double>(i) + 0.2;
    const double c = std::cos(a), s = std::sin(a);
    const double tx = std::fabs(c) > 1e-9 ? 3.0 / std::fabs(c) : 1e9;
    const double ty = std::fabs(s) > 1e-9 ? 2.0 / std::fabs(s) : 1e9;
    ranges[i] = static_cast<uint16_t>(std::lround(std::min(tx, ty) * 1000.0));
  }
  icam::slam::Scan scan;
  scan.range_mm = ranges.data();
  scan.count = static_cast<uint16_t>(ranges.size());
  scan.angle_first_rad = -2.356f;
  scan.angle_step_rad = 0.01745f;
  scan.range_min_mm = 20;
  scan.range_max_mm = 30000;
  HeadingStorage<768> shared;
  HeadingEstimator est(shared.scratch());
  StandaloneHeadingEstimator<> own;
  est.reset(0.0f);
  own.reset(0.0f);
  for (int k = 0; k < 3; ++k) {
    const HeadingResult a = est.update(scan);
    const HeadingResult b = own.update(scan);
    ASSERT_TRUE(b.valid);
    EXPECT_EQ(a.valid, b.valid);
    EXPECT_EQ(a.yaw_rad, b.yaw_rad);  // bit for bit
    EXPECT_EQ(a.quality, b.quality);
    EXPECT_EQ(a.wall_runs, b.wall_runs);
    for (auto& p : shared.points) p = icam::slam::Point2{-1.0f, 99.0f};  // the next user
    for (auto& d : shared.directions) d = 12345;
  }
  EXPECT_NEAR(est.yaw_rad(), 0.2f, 0.01f);
}

}  // namespace
}  // namespace icam::heading
