// Laser odometry by point-to-line ICP (target/slam scan_icp.h) on synthetic scans whose true
// motion is known: a room's displacement recovered with a heading error, a featureless
// corridor's length reported unmeasured (and measured once its far end is in view), walls
// seen at a grazing angle not biasing the move along them, bad scans refused and counted,
// and the keyframe kept while the vehicle stands and replaced when it has moved or turned.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "target/slam/param_check.h"
#include "target/slam/scan_icp.h"
#include "target/slam/scan_translation.h"
#include "tests/target/slam/sim_world.h"

namespace icam::slam {
namespace {

using test::make_scan;
using test::ScanSpec;
using test::SimScan;
using test::World;

constexpr uint32_t kPeriodMs = 200;
constexpr double kDegToRad = 3.14159265358979 / 180.0;

// The SICK's geometry on the real logs: 181 beams over 180 deg, 1 deg apart, 40 m.
ScanSpec sick_40m() {
  ScanSpec spec = ScanSpec::sick180();
  spec.range_max_mm = 40000;
  spec.noise_sigma_m = 0.01;
  return spec;
}

// A 10 x 7 m room with a cupboard and a pillar: every direction constrained.
World room() {
  World w;
  w.add_box(-4.0, -3.0, 6.0, 4.0);
  w.add_box(2.0, 2.5, 3.5, 3.2);
  w.add_box(-2.0, -1.8, -1.6, -1.4);
  return w;
}

// Side walls at y = +-1.5 m, 100 m long: nothing across x.
World featureless_corridor() { return test::corridor_world(1.5, -50.0, 50.0); }

// The same with its far end 16 m ahead of the start, a wall 3 m wide across it.
World corridor_with_far_end() {
  World w = featureless_corridor();
  w.add(16.0, -1.5, 16.0, 1.5);
  return w;
}

ScanIcpResult measure_at(ScanIcpTracker& t, const World& w, double x, double y, double yaw, double yaw_error,
                         int k, std::mt19937& rng, const ScanSpec& spec = sick_40m()) {
  SimScan s;
  const uint32_t now_ms = static_cast<uint32_t>(k) * kPeriodMs;
  make_scan(w, x, y, yaw, spec, rng, now_ms, s);
  return t.measure(s.scan, static_cast<float>(yaw + yaw_error), now_ms);
}

TEST(ScanIcp, DefaultParametersPassTheirChecks) {
  EXPECT_TRUE(check(ScanIcpParams{}).ok()) << check(ScanIcpParams{}).field;
  ScanIcpParams p;
  p.max_range_m = 100.0f;
  EXPECT_EQ(check(p).error, ParamError::kOutOfRange);
  EXPECT_STREQ(check(p).field, "scan_icp.max_range_m");
  p = ScanIcpParams{};
  p.gate_end_m = 0.8f;  // above the start: the gate would grow
  EXPECT_EQ(check(p).error, ParamError::kInconsistent);
  EXPECT_STREQ(check(p).field, "scan_icp.gate_end_m");
}

// The vehicle drives a curve through the room (0.1-0.2 m a scan) while turning; the heading
// it is given is 1 deg off (constant: the keyframe's and the scan's headings agree) for half
// the run and then drifts by 0.1 deg a scan (the rotation refinement absorbs it).
TEST(ScanIcp, RoomDisplacementRecoveredPerAxis) {
  const World w = room();
  std::mt19937 rng(31);
  StandaloneScanIcpTracker<> t;
  double x = -2.0, y = 0.0, yaw = 0.0;
  double prev_x = x, prev_y = y;
  for (int k = 0; k <= 30; ++k) {
    const double yaw_error = (1.0 + (k > 15 ? 0.1 * (k - 15) : 0.0)) * kDegToRad;
    const ScanIcpResult r = measure_at(t, w, x, y, yaw, yaw_error, k, rng);
    if (k == 0) {
      EXPECT_EQ(r.status, IcpStatus::kFirstScan);
      EXPECT_FALSE(r.translation.x.valid);
      EXPECT_FALSE(r.translation.y.valid);
    } else {
      ASSERT_EQ(r.status, IcpStatus::kMatched) << k;
      ASSERT_TRUE(r.translation.x.valid) << k;
      ASSERT_TRUE(r.translation.y.valid) << k;
      EXPECT_FALSE(r.translation.x.coasted) << k;
      EXPECT_FALSE(r.translation.y.coasted) << k;
      // The displacement in the world frame the heading puts the scan in.
      const double c = std::cos(yaw_error), s = std::sin(yaw_error);
      const double dx = x - prev_x, dy = y - prev_y;
      EXPECT_NEAR(r.translation.x.move_m, c * dx - s * dy, 0.01) << k;
      EXPECT_NEAR(r.translation.y.move_m, s * dx + c * dy, 0.01) << k;
      EXPECT_GT(r.information_x, ScanIcpParams{}.min_axis_information) << k;
      EXPECT_GT(r.information_y, ScanIcpParams{}.min_axis_information) << k;
    }
    prev_x = x;
    prev_y = y;
    x += 0.15;
    y += 0.1 * std::sin(0.3 * k);
    yaw += 2.0 * kDegToRad;
  }
}

// With nothing across the corridor the move along it is not measured (not guessed), the
// move across it is; with coasting off nothing is reported along it.
TEST(ScanIcp, FeaturelessCorridorLeavesItsLengthUnmeasured) {
  const World w = featureless_corridor();
  std::mt19937 rng(32);
  ScanIcpParams p;
  p.coast_s = 0.0f;
  StandaloneScanIcpTracker<> t(p);
  for (int k = 0; k <= 20; ++k) {
    const double y = 0.2 * std::sin(0.2 * k), prev_y = 0.2 * std::sin(0.2 * (k - 1));
    const ScanIcpResult r = measure_at(t, w, 0.15 * k, y, 0.0, 0.0, k, rng);
    if (k == 0) continue;
    EXPECT_FALSE(r.translation.x.valid) << k << " moved " << r.translation.x.move_m;
    EXPECT_LT(r.information_x, p.min_axis_information) << k;
    ASSERT_TRUE(r.translation.y.valid) << k;
    EXPECT_NEAR(r.translation.y.move_m, y - prev_y, 0.01) << k;
  }
}

// The same corridor with its end wall 16 m ahead (10-16 m over the run), beyond the
// histograms' 12 m at first: a few points on it (3 m wide, 1 deg beams: 11-17 points)
// measure the move along the corridor, and the
// side walls' far points (fixed bearings at a grazing angle, they move with the vehicle) do
// not pull the answer towards zero: the summed move is within 1 % of the true one. The
// histograms (scan_translation.h) on the same scans read it short.
TEST(ScanIcp, GrazingSideWallsDoNotBiasTheMoveAlongThem) {
  const World w = corridor_with_far_end();
  std::mt19937 rng(33);
  StandaloneScanIcpTracker<> t;
  ScanTranslationParams hp;
  hp.max_range_m = 24.0f;  // the histograms span 12 m either side at 5 cm: let them see the far end
  StandaloneScanTranslationTracker<> h(hp);
  double icp_sum_m = 0.0, hist_sum_m = 0.0, true_sum_m = 0.0;
  constexpr double kStep_m = 0.15;
  int measured = 0;
  for (int k = 0; k <= 40; ++k) {
    SimScan s;
    const uint32_t now_ms = static_cast<uint32_t>(k) * kPeriodMs;
    make_scan(w, kStep_m * k, 0.3, 0.0, sick_40m(), rng, now_ms, s);
    const ScanIcpResult r = t.measure(s.scan, 0.0f, now_ms);
    const ScanTranslation m = h.measure(s.scan, 0.0f, now_ms);
    if (k == 0) continue;
    ASSERT_TRUE(r.translation.x.valid) << k << " info " << r.information_x << " matches " << r.matches << " of "
                                        << r.points << " status " << static_cast<int>(r.status);
    if (!r.translation.x.coasted) ++measured;
    EXPECT_NEAR(r.translation.x.move_m, kStep_m, 0.02) << k;
    icp_sum_m += r.translation.x.move_m;
    hist_sum_m += m.x.valid ? m.x.move_m : 0.0;
    true_sum_m += kStep_m;
  }
  EXPECT_EQ(measured, 40);
  EXPECT_NEAR(icp_sum_m / true_sum_m, 1.0, 0.01);
  EXPECT_LT(hist_sum_m / true_sum_m, 0.99);  // what the point-to-line residual removes
  std::printf("grazing corridor: ICP %.4f, histograms %.4f of the true move\n", icp_sum_m / true_sum_m,
              hist_sum_m / true_sum_m);
}

TEST(ScanIcp, InvalidAndEmptyScansAreRefusedAndForgetTheKeyframe) {
  const World w = room();
  std::mt19937 rng(34);
  StandaloneScanIcpTracker<> t;
  SimScan good;
  make_scan(w, 0.0, 0.0, 0.0, sick_40m(), rng, 0, good);
  EXPECT_EQ(t.measure(good.scan, 0.0f, 0).status, IcpStatus::kFirstScan);

  Scan none = good.scan;
  none.range_mm = nullptr;
  Scan empty = good.scan;
  empty.count = 0;
  Scan no_step = good.scan;
  no_step.angle_step_rad = 0.0f;
  for (const Scan* bad : {&none, &empty, &no_step}) {
    const ScanIcpResult r = t.measure(*bad, 0.0f, kPeriodMs);
    EXPECT_EQ(r.status, IcpStatus::kInvalidScan);
    EXPECT_FALSE(r.translation.x.valid);
    EXPECT_FALSE(r.translation.y.valid);
  }
  EXPECT_EQ(t.measure(good.scan, std::numeric_limits<float>::quiet_NaN(), kPeriodMs).status, IcpStatus::kInvalidScan);
  // The keyframe was forgotten: the next good scan starts afresh.
  EXPECT_EQ(t.measure(good.scan, 0.0f, 2 * kPeriodMs).status, IcpStatus::kFirstScan);

  // A scan of error codes only (nothing in range): no matches, no measurement, and the
  // empty scan becomes the reference, so the one after it is not measured either.
  SimScan blind;
  ScanSpec spec = sick_40m();
  spec.dropout_probability = 1.0;
  make_scan(w, 0.0, 0.0, 0.0, spec, rng, 3 * kPeriodMs, blind);
  ScanIcpResult r = t.measure(blind.scan, 0.0f, 3 * kPeriodMs);
  EXPECT_EQ(r.status, IcpStatus::kTooFewMatches);
  EXPECT_EQ(r.points, 0);
  EXPECT_TRUE(r.keyframe_replaced);
  r = t.measure(good.scan, 0.0f, 4 * kPeriodMs);
  EXPECT_EQ(r.status, IcpStatus::kTooFewMatches);
  EXPECT_FALSE(r.translation.x.valid);
  r = t.measure(good.scan, 0.0f, 5 * kPeriodMs);
  EXPECT_EQ(r.status, IcpStatus::kMatched);
  EXPECT_NEAR(r.translation.x.move_m, 0.0, 0.01);
}

TEST(ScanIcp, MoreBeamsThanTheBuffersHoldAreTruncatedAndReported) {
  const World w = room();
  std::mt19937 rng(35);
  StandaloneScanIcpTracker<120> t;  // 181 beams
  SimScan a;
  make_scan(w, 0.0, 0.0, 0.0, sick_40m(), rng, 0, a);
  const ScanIcpResult r = t.measure(a.scan, 0.0f, 0);
  EXPECT_TRUE(r.truncated);
  EXPECT_LE(r.points, 120);
  SimScan b;
  make_scan(w, 0.1, 0.0, 0.0, sick_40m(), rng, kPeriodMs, b);
  const ScanIcpResult m = t.measure(b.scan, 0.0f, kPeriodMs);
  EXPECT_TRUE(m.truncated);
  ASSERT_EQ(m.status, IcpStatus::kMatched);
  ASSERT_TRUE(m.translation.x.valid);
  EXPECT_NEAR(m.translation.x.move_m, 0.1, 0.01);
}

// Standing still, every scan is compared with the same keyframe: the summed moves are the
// last scan's offset from it (noise), not a random walk of per-scan errors. Driving on, the
// keyframe is replaced every keyframe_distance_m; turning on the spot, every keyframe_turn_rad.
TEST(ScanIcp, KeyframeKeptWhileStillAndReplacedAfterAMoveOrATurn) {
  const World w = room();
  std::mt19937 rng(36);
  ScanIcpParams p;  // keyframe_distance_m 0.5, keyframe_turn 15 deg
  StandaloneScanIcpTracker<> t(p);
  double sum_x = 0.0, sum_y = 0.0;
  int k = 0;
  for (; k < 30; ++k) {
    const ScanIcpResult r = measure_at(t, w, 0.0, 0.0, 0.0, 0.0, k, rng);
    if (k == 0) continue;
    EXPECT_FALSE(r.keyframe_replaced) << k;
    sum_x += r.translation.x.move_m;
    sum_y += r.translation.y.move_m;
  }
  EXPECT_EQ(t.keyframes(), 1u);
  EXPECT_LT(std::hypot(sum_x, sum_y), 0.005);

  // 0.12 m a scan: the vehicle is more than 0.5 m from the keyframe on the 5th scan.
  int replaced = 0;
  for (int j = 1; j <= 20; ++j, ++k) {
    const ScanIcpResult r = measure_at(t, w, 0.12 * j, 0.0, 0.0, 0.0, k, rng);
    ASSERT_TRUE(r.translation.x.valid) << j;
    EXPECT_NEAR(r.translation.x.move_m, 0.12, 0.01) << j;
    replaced += r.keyframe_replaced ? 1 : 0;
  }
  EXPECT_EQ(replaced, 4);  // at 0.6, 1.2, 1.8, 2.4 m

  // Turning on the spot at 4 deg a scan: replaced every 4th scan (16 deg > 15 deg).
  const uint32_t before = t.keyframes();
  for (int j = 1; j <= 16; ++j, ++k) {
    const ScanIcpResult r = measure_at(t, w, 2.4, 0.0, 4.0 * j * kDegToRad, 0.0, k, rng);
    ASSERT_TRUE(r.translation.x.valid) << j;
    EXPECT_NEAR(r.translation.x.move_m, 0.0, 0.01) << j;
    EXPECT_NEAR(r.translation.y.move_m, 0.0, 0.01) << j;
  }
  EXPECT_EQ(t.keyframes() - before, 4u);
}

// Keyframes 1 m apart (the Radish logs: one scan a metre): from the zero-motion start the
// gate (0.5 m) does not reach the answer; the histograms' coarse move as a second start does.
TEST(ScanIcp, ACoarseGuessReachesAMoveBeyondTheGate) {
  const World w = room();
  std::mt19937 rng(37);
  ScanIcpParams p;
  p.max_speed_mps = 2.0f;
  StandaloneScanIcpTracker<> t(p);
  SimScan a, b;
  make_scan(w, -2.5, 0.0, 0.0, sick_40m(), rng, 0, a);
  make_scan(w, -1.5, 0.0, 0.0, sick_40m(), rng, 1000, b);
  (void)t.measure(a.scan, 0.0f, 0);
  ScanTranslation guess;
  guess.x.valid = true;
  guess.x.move_m = 0.9f;  // 10 cm off, as a histogram bin or two might be
  const ScanIcpResult r = t.measure(b.scan, 0.0f, 1000, &guess);
  ASSERT_TRUE(r.translation.x.valid);
  EXPECT_NEAR(r.translation.x.move_m, 1.0, 0.01);

  // Without the guess, from zero motion, the same step is not found.
  StandaloneScanIcpTracker<> u(p);
  (void)u.measure(a.scan, 0.0f, 0);
  const ScanIcpResult v = u.measure(b.scan, 0.0f, 1000);
  EXPECT_FALSE(v.translation.x.valid && std::fabs(v.translation.x.move_m - 1.0) < 0.01);
}

// A keyframe taken with a yaw 2 deg off and then turned by -2 deg (turn_keyframe: the caller
// learnt the scan's yaw afterwards) carries the true yaw: the next scan, at the same pose and
// given its true yaw, needs no refinement. Not turned, the refinement takes the scan onto
// the keyframe's wrong yaw.
TEST(ScanIcp, ATurnedKeyframeCarriesTheYawItWasTurnedTo) {
  const World w = room();
  std::mt19937 rng(38);
  const float off_rad = static_cast<float>(2.0 * kDegToRad);
  SimScan a, b;
  make_scan(w, 0.5, 0.3, 0.0, sick_40m(), rng, 0, a);
  make_scan(w, 0.5, 0.3, 0.0, sick_40m(), rng, kPeriodMs, b);
  StandaloneScanIcpTracker<> turned;
  (void)turned.measure(a.scan, off_rad, 0);
  turned.turn_keyframe(-off_rad);
  const ScanIcpResult r = turned.measure(b.scan, 0.0f, kPeriodMs);
  ASSERT_EQ(r.status, IcpStatus::kMatched);
  EXPECT_NEAR(r.rotation_rad, 0.0, 0.2 * kDegToRad);
  EXPECT_NEAR(r.translation.x.move_m, 0.0, 0.01);
  EXPECT_NEAR(r.translation.y.move_m, 0.0, 0.01);

  StandaloneScanIcpTracker<> kept;
  (void)kept.measure(a.scan, off_rad, 0);
  const ScanIcpResult k = kept.measure(b.scan, 0.0f, kPeriodMs);
  ASSERT_EQ(k.status, IcpStatus::kMatched);
  EXPECT_NEAR(k.rotation_rad, off_rad, 0.3 * kDegToRad);

  // Without a keyframe nothing happens (and nothing breaks).
  StandaloneScanIcpTracker<> none;
  none.turn_keyframe(0.1f);
  EXPECT_EQ(none.measure(a.scan, 0.0f, 0).status, IcpStatus::kFirstScan);
}

// A turn of 8 deg the given yaw does not know is beyond the +-3 deg refinement; a second yaw
// start near it (the heading's measured turn) reaches it, and the result says which start
// the refinement is relative to. From the given yaw alone the turn is not found.
TEST(ScanIcp, ASecondYawStartReachesATurnBeyondTheRefinement) {
  const World w = room();
  std::mt19937 rng(39);
  const double turn_rad = 8.0 * kDegToRad;
  SimScan a, b;
  make_scan(w, 0.0, 0.0, 0.0, sick_40m(), rng, 0, a);
  make_scan(w, 0.05, 0.0, turn_rad, sick_40m(), rng, kPeriodMs, b);
  StandaloneScanIcpTracker<> t;
  (void)t.measure(a.scan, 0.0f, 0);
  const float other_rad = static_cast<float>(7.0 * kDegToRad);
  const ScanIcpResult r = t.measure(b.scan, 0.0f, kPeriodMs, nullptr, &other_rad);
  ASSERT_EQ(r.status, IcpStatus::kMatched);
  EXPECT_FLOAT_EQ(r.start_yaw_rad, other_rad);
  EXPECT_NEAR(r.start_yaw_rad + r.rotation_rad, turn_rad, 0.2 * kDegToRad);
  EXPECT_NEAR(r.translation.x.move_m, 0.05, 0.01);

  StandaloneScanIcpTracker<> u;
  (void)u.measure(a.scan, 0.0f, 0);
  const ScanIcpResult v = u.measure(b.scan, 0.0f, kPeriodMs);
  EXPECT_FLOAT_EQ(v.start_yaw_rad, 0.0f);
  EXPECT_GT(std::fabs(v.start_yaw_rad + v.rotation_rad - turn_rad), 1.0 * kDegToRad);
}

}  // namespace
}  // namespace icam::slam
