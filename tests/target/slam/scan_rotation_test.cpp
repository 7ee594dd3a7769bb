// The scan-to-scan rotation (target/heading scan_rotation.h) and the heading estimator's
// use of it (HeadingParams::track_rotation): the turn between two scans of a scene that is
// not orthogonal, and a spin faster than continuity alone can follow.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "target/heading/heading_estimator.h"
#include "target/heading/scan_rotation.h"
#include "target/slam/angles.h"
#include "tests/target/slam/sim_world.h"

namespace icam::heading {
namespace {

using icam::slam::test::make_scan;
using icam::slam::test::ScanSpec;
using icam::slam::test::SimScan;
using icam::slam::test::World;

constexpr double kDeg = 3.14159265358979 / 180.0;

// A room with walls at 0, 25, 70, 115 and 160 degrees: no two of them orthogonal, so the
// folded (Manhattan) histogram has no single peak, but every wall is a surface direction.
World slanted_room() {
  World w;
  const double r = 5.0;
  const double a[5] = {0.0, 72.0, 144.0, 216.0, 288.0};
  const double skew[5] = {0.0, 13.0, -8.0, 21.0, -5.0};
  for (int i = 0; i < 5; ++i) {
    const double a0 = (a[i] + skew[i]) * kDeg, a1 = (a[(i + 1) % 5] + skew[(i + 1) % 5]) * kDeg;
    w.add(r * std::cos(a0), r * std::sin(a0), r * std::cos(a1), r * std::sin(a1));
  }
  return w;
}

// The directions of one scan into the tracker, as HeadingEstimator feeds it.
void feed(ScanRotationTracker& t, const World& w, double x, double y, double yaw, std::mt19937& rng) {
  SimScan s;
  make_scan(w, x, y, yaw, ScanSpec::utm30lx(), rng, 0, s);
  t.begin_scan();
  const ScanSpec spec = ScanSpec::utm30lx();
  // Directions of consecutive-point chords over 5 beams: enough for a test scene without
  // the heading's local fits.
  for (uint16_t i = 0; i + 5 < s.scan.count; ++i) {
    const uint16_t r0 = s.range_mm[i], r1 = s.range_mm[i + 5];
    if (r0 == 0 || r1 == 0) continue;
    const double a0 = spec.first_rad + i * spec.step_rad, a1 = spec.first_rad + (i + 5) * spec.step_rad;
    const double x0 = r0 * 1e-3 * std::cos(a0), y0 = r0 * 1e-3 * std::sin(a0);
    const double x1 = r1 * 1e-3 * std::cos(a1), y1 = r1 * 1e-3 * std::sin(a1);
    if (std::hypot(x1 - x0, y1 - y0) > 0.5) continue;
    t.add(static_cast<float>(std::atan2(y1 - y0, x1 - x0)), 1.0f);
  }
}

TEST(ScanRotation, TurnBetweenTwoScansOfASlantedRoom) {
  const World w = slanted_room();
  HeadingParams p;
  for (const double turn_deg : {-40.0, -17.0, -3.0, 0.0, 8.0, 25.0, 44.0}) {
    std::mt19937 rng(7);
    ScanRotationTracker t;
    t.clear();
    feed(t, w, 0.3, -0.2, 10.0 * kDeg, rng);
    EXPECT_FALSE(t.measure(0.0f, p).valid) << "no previous scan";
    // The vehicle also moved 0.2 m: directions do not care.
    feed(t, w, 0.5, -0.2, (10.0 + turn_deg) * kDeg, rng);
    const ScanRotation r = t.measure(0.0f, p);
    ASSERT_TRUE(r.valid) << turn_deg;
    EXPECT_NEAR(r.rotation_rad / kDeg, turn_deg, 0.5) << turn_deg;
    EXPECT_GT(r.quality, 0.8f) << turn_deg;
  }
}

TEST(ScanRotation, SearchIsAroundThePredictedTurnAndAnEmptyScanIsNotARotation) {
  const World w = slanted_room();
  HeadingParams p;
  p.rotation_search_rad = static_cast<float>(20.0 * kDeg);
  std::mt19937 rng(8);
  ScanRotationTracker t;
  t.clear();
  feed(t, w, 0.0, 0.0, 0.0, rng);
  (void)t.measure(0.0f, p);
  // 60 degrees is outside +-20 of a zero prediction but inside it around 55.
  feed(t, w, 0.0, 0.0, 60.0 * kDeg, rng);
  const ScanRotation near = t.measure(static_cast<float>(55.0 * kDeg), p);
  ASSERT_TRUE(near.valid);
  EXPECT_NEAR(near.rotation_rad / kDeg, 5.0 + 55.0, 0.5);
  // No directions at all: not comparable.
  t.begin_scan();
  EXPECT_FALSE(t.measure(0.0f, p).valid);
}

// Spins on the spot in a room at turn_deg per scan; the largest heading error.
double spin_max_error_deg(bool track_rotation, double turn_deg) {
  World w;
  w.add_box(-4.0, -3.0, 5.0, 3.5);
  HeadingParams p;
  p.track_rotation = track_rotation;
  StandaloneHeadingEstimator<> est(p);
  est.reset(static_cast<float>(turn_deg * kDeg));
  std::mt19937 rng(9);
  double max_err = 0.0;
  for (int k = 1; k <= 30; ++k) {
    const double yaw = k * turn_deg * kDeg;
    SimScan s;
    make_scan(w, 0.5, 0.2, yaw, ScanSpec::utm30lx(), rng, static_cast<uint32_t>(k * 200), s);
    const HeadingResult h = est.update(s.scan);  // continuity from the previous heading only
    // The first scan after reset() has nothing to be compared with.
    EXPECT_EQ(h.rotation_valid, track_rotation && k > 1) << k << " quality " << h.rotation_quality;
    max_err = std::max(max_err, std::fabs(h.yaw_rad - yaw) / kDeg);
  }
  return max_err;
}

TEST(ScanRotation, HeadingFollowsASpinFasterThanContinuityAlone) {
  // 40 degrees a scan is beyond max_yaw_change (30): from the previous heading alone the
  // nearest solution is the wrong quarter, 50 degrees back.
  EXPECT_GT(spin_max_error_deg(false, 40.0), 45.0);
  // The measured turn puts the prediction next to the right quarter.
  EXPECT_LT(spin_max_error_deg(true, 40.0), 0.5);
  // A slow spin: the same with or without.
  EXPECT_LT(spin_max_error_deg(false, 10.0), 0.5);
  EXPECT_LT(spin_max_error_deg(true, 10.0), 0.5);
}

}  // namespace
}  // namespace icam::heading
