// The whole SLAM on a simulated loop: a ring corridor 4 m wide around a central block
// (144 m2 of floor), flown at 0.3 m/s with 5 Hz scans, the heading from target/heading, the
// map updated at 1 Hz. The map must reproduce the floor plan and the loop must close.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "target/heading/heading_estimator.h"
#include "target/slam/ortho_slam.h"
#include "tests/target/slam/map_metrics.h"
#include "tests/target/slam/sim_world.h"

namespace icam::slam {
namespace {

using test::evaluate_map;
using test::make_scan;
using test::MapQuality;
using test::ScanSpec;
using test::SimScan;
using test::World;

constexpr double kDeg = 3.14159265358979 / 180.0;

// The ring's centre line, a rectangle through (0,0), (11,0), (11,7), (0,7), at `speed`.
void ring_path(double s, double& x, double& y) {
  const double perimeter = 36.0;
  s = std::fmod(s, perimeter);
  if (s < 11.0) { x = s; y = 0.0; return; }
  s -= 11.0;
  if (s < 7.0) { x = 11.0; y = s; return; }
  s -= 7.0;
  if (s < 11.0) { x = 11.0 - s; y = 7.0; return; }
  s -= 11.0;
  x = 0.0;
  y = 7.0 - s;
}

struct LoopRun {
  MapQuality quality;
  double heading_rms_deg = 0.0;
  double final_error_m = 0.0;
  double max_error_m = 0.0;
  int unconstrained_steps = 0;
  bool map_full = false;
  uint32_t backcorrections = 0;  // loop closing (target/slam loop_closure.h)
  uint32_t loops_closed = 0;
};

// speed_swing: the speed varies by this fraction around 0.3 m/s (the controllers are not
// perfect), so a constant-velocity prediction is wrong where nothing measures an axis.
// face_travel: the vehicle turns to face its direction of travel, a quarter turn at each
// corner at 30 deg/s (else it keeps facing +x, with a wandering yaw).
LoopRun fly_loop(const World& world, const ScanSpec& spec, uint32_t seed, double laps,
                 bool verbose, double speed_swing = 0.0, bool face_travel = false,
                 const SlamParams& params = SlamParams{}) {
  std::mt19937 rng(seed);
  const double speed_mps = 0.3, period_s = 0.2;
  // Enough steps to fly the laps at the slowest speed; the flight ends at the start.
  const int max_steps = static_cast<int>(laps * 36.0 / (speed_mps * (1.0 - speed_swing) * period_s)) + 1;
  double s_m = 0.0;  // distance flown along the path
  heading::StandaloneHeadingEstimator<> heading;
  StandaloneOrthoSlam<> slam(params);
  heading.reset(0.0f);
  slam.reset(Pose2{0.0f, 0.0f, 0.0f});
  LoopRun run;
  double sum2 = 0.0;
  int k = 0;
  for (; k <= max_steps; ++k) {
    const double t = k * period_s;
    double x, y;
    if (k > 0) s_m += speed_mps * (1.0 + speed_swing * std::sin(0.35 * t)) * period_s;
    const bool last = s_m >= laps * 36.0;
    if (last) s_m = laps * 36.0;  // the last scan exactly at the start
    ring_path(s_m, x, y);
    // A wandering yaw: the quadrotor does not hold its heading perfectly.
    double yaw = 8.0 * kDeg * std::sin(0.11 * t) + 2.0 * kDeg * std::sin(0.7 * t);
    if (face_travel) {
      // Quarter turns over the last 0.9 m of path before each corner (path lengths 11, 18,
      // 29, 36 per lap; 3 s at 0.3 m/s: 30 deg/s).
      const double lap_s = std::fmod(s_m, 36.0);
      const double laps_done = std::floor(s_m / 36.0);
      double turns = 4.0 * laps_done;
      for (double corner : {11.0, 18.0, 29.0, 36.0}) {
        turns += std::clamp((lap_s - corner + 0.9) / 0.9, 0.0, 1.0);
      }
      yaw = turns * 90.0 * kDeg + 3.0 * kDeg * std::sin(0.7 * t);
    }
    SimScan s;
    make_scan(world, x, y, yaw, spec, rng, static_cast<uint32_t>(k * 200), s);
    const heading::HeadingResult h = heading.update(s.scan);
    sum2 += std::pow((h.yaw_rad - yaw) / kDeg, 2);
    if (verbose && std::fabs(h.yaw_rad - yaw) > kDeg) {
      std::printf("k %4d heading error %.2f deg (true %.1f, valid %d, quality %.2f)\n", k,
                  (h.yaw_rad - yaw) / kDeg, yaw / kDeg, h.valid, h.quality);
    }
    const StepResult r = slam.step(s.scan, h.yaw_rad, static_cast<uint32_t>(k * 200), k % 5 == 0);
    const double err = std::hypot(r.pose.x_m - x, r.pose.y_m - y);
    run.max_error_m = std::max(run.max_error_m, err);
    if (!r.x_constrained || !r.y_constrained) ++run.unconstrained_steps;
    if (std::getenv("ICAM_SLAM_TRACE") != nullptr) {
      std::printf("T %d %.3f %.3f %.3f %.3f %d %d\n", k, x, y, r.pose.x_m - x, r.pose.y_m - y, r.x_constrained, r.y_constrained);
    }
    if (verbose && (k % 50 == 0 || err > 0.1)) {
      std::printf("k %4d true (%6.2f %6.2f) est (%6.2f %6.2f) err %.3f cx %d cy %d ex %d ey %d lines %u/%u map %u\n",
                  k, x, y, r.pose.x_m, r.pose.y_m, err, r.x_constrained, r.y_constrained, r.end_candidates_x, r.end_candidates_y,
                  r.lines_orthogonal, r.lines_extracted, r.map_lines);
    }
    if (verbose && (r.loop_x || r.loop_y || r.backcorrected_x || r.backcorrected_y)) {
      std::printf("k %4d true (%6.2f %6.2f) loop x %d y %d jump x %d y %d correction (%.3f %.3f) lines moved %u\n", k, x, y,
                  r.loop_x, r.loop_y, r.backcorrected_x, r.backcorrected_y, r.correction_x_m, r.correction_y_m,
                  r.lines_backcorrected);
    }
    run.map_full = run.map_full || r.map_full;
    if (last) {
      run.final_error_m = err;
      break;
    }
  }
  run.heading_rms_deg = std::sqrt(sum2 / (k + 1));
  run.quality = evaluate_map(slam.map(), world);
  run.backcorrections = slam.backcorrections();
  run.loops_closed = slam.loops_closed();
  if (verbose) test::print_map(slam.map());
  return run;
}

void report(const char* name, const LoopRun& run) {
  std::printf(
      "%s: heading rms %.3f deg, map %d lines %.1f m, mean err %.4f m, max err %.3f m, "
      "within 10 cm %.1f%%, double lines %d, final pos err %.3f m, max pos err %.3f m, "
      "steps with an unmeasured axis %d\n",
      name, run.heading_rms_deg, run.quality.lines, run.quality.length_m,
      run.quality.mean_error_m, run.quality.max_error_m, 100.0 * run.quality.within_10cm,
      run.quality.double_lines, run.final_error_m, run.max_error_m, run.unconstrained_steps);
}

void expect_mission_criteria(const LoopRun& run) {
  EXPECT_LE(run.heading_rms_deg, 1.0);
  EXPECT_LE(run.quality.mean_error_m, 0.05);
  EXPECT_LE(run.quality.max_error_m, 0.15);
  EXPECT_GE(run.quality.within_10cm, 0.95);
  EXPECT_EQ(run.quality.double_lines, 0);
  EXPECT_LE(run.final_error_m, 0.15);
  EXPECT_FALSE(run.map_full);
}

TEST(SlamLoop, RingCorridorReproducesTheFloorPlanAndCloses) {
  ScanSpec spec;  // UTM-30LX, 271 values at 1 degree
  spec.noise_sigma_m = 0.01;
  spec.dropout_probability = 0.02;
  const bool verbose = std::getenv("ICAM_SLAM_VERBOSE") != nullptr;
  const LoopRun run = fly_loop(test::ring_world(), spec, 21, 1.0, verbose);
  report("ring loop, sigma 10 mm", run);
  expect_mission_criteria(run);
  // The map covers the floor plan: 2 * (15 + 11) + 2 * (7 + 3) = 72 m of walls.
  EXPECT_GE(run.quality.length_m, 60.0);
}

TEST(SlamLoop, RingCorridorWithNoisierRangesAndTwoLaps) {
  ScanSpec spec;
  spec.noise_sigma_m = 0.02;
  spec.dropout_probability = 0.05;
  const LoopRun run = fly_loop(test::ring_world(), spec, 22, 2.0, false);
  report("ring two laps, sigma 20 mm", run);
  expect_mission_criteria(run);
}

TEST(SlamLoop, ShortRangeScannerDriftsInTheCorridorsAndTheLoopCloses) {
  // URG-04LX: 4 m reach, 681 steps over 240 degrees. In the middle of the 11 m corridors no
  // end wall is in reach, so the position along them is the (wrong, the speed varies by
  // 5 %) constant-velocity prediction; seeing the walls at the start again must pull the
  // pose back.
  ScanSpec spec = ScanSpec::urg04lx();
  spec.noise_sigma_m = 0.01;
  spec.dropout_probability = 0.02;
  const bool verbose = std::getenv("ICAM_SLAM_VERBOSE") != nullptr;
  const LoopRun run = fly_loop(test::ring_world(), spec, 23, 1.0, verbose, 0.05);
  report("ring loop, URG-04LX 4 m, speed +-5%", run);
  EXPECT_GT(run.unconstrained_steps, 200);  // the drift case really happened
  EXPECT_GT(run.max_error_m, 0.3);          // ... and drifted
  // The loop closes: the walls of the start pull the pose back.
  EXPECT_LE(run.final_error_m, 0.15);
  EXPECT_EQ(run.quality.double_lines, 0);
  // Lines mapped while drifting keep their error (the paper's map has no back-correction),
  // so the map is held to looser bounds here than with the 30 m scanner.
  EXPECT_LE(run.quality.mean_error_m, 0.08);
  EXPECT_GE(run.quality.within_10cm, 0.70);
}

TEST(SlamLoop, LoopClosingOnTheShortRangeLoopSpreadsTheJumpsBackAndDoesNoHarm) {
  // The URG-04LX loop with loop closing on: each axis comes back from a dead-reckoned
  // stretch with a jump of about 0.5 m onto the walls of the start, which is spread back
  // over that stretch. The walls first seen during the *earlier* stretches (the east and
  // north walls, 0.14 and 0.07 m off) were mapped where the drift put them and measured
  // against since: nothing tells the loop how much of its error is theirs, so they keep it
  // (a least-squares split over both stretches moved them the other way by as much).
  ScanSpec spec = ScanSpec::urg04lx();
  spec.noise_sigma_m = 0.01;
  spec.dropout_probability = 0.02;
  SlamParams p;
  p.loop_closing = false;
  const LoopRun off = fly_loop(test::ring_world(), spec, 23, 1.0, false, 0.05, false, p);
  p.loop_closing = true;
  const LoopRun on = fly_loop(test::ring_world(), spec, 23, 1.0, std::getenv("ICAM_SLAM_VERBOSE") != nullptr, 0.05,
                              false, p);
  report("ring loop, URG-04LX 4 m, speed +-5%, loop closing", on);
  EXPECT_EQ(off.backcorrections, 0u);
  EXPECT_GE(on.backcorrections, 2u);  // x and y each came back with a jump
  EXPECT_EQ(on.loops_closed, 0u);     // within the normal search: no wide-search loop
  EXPECT_LE(on.final_error_m, 0.15);
  EXPECT_EQ(on.quality.double_lines, 0);
  EXPECT_LE(on.quality.mean_error_m, off.quality.mean_error_m + 0.002);
  EXPECT_GE(on.quality.within_10cm, off.quality.within_10cm - 0.01);
}

TEST(SlamLoop, FacingTheDirectionOfTravelTurnsAQuarterAtEachCorner) {
  // The yaw unwraps through a full turn over the loop; the scans turn with the vehicle.
  ScanSpec spec;
  spec.noise_sigma_m = 0.015;
  spec.dropout_probability = 0.03;
  const bool verbose = std::getenv("ICAM_SLAM_VERBOSE") != nullptr;
  const LoopRun run = fly_loop(test::ring_world(), spec, 26, 1.0, verbose, 0.1, true);
  report("ring loop facing the travel direction", run);
  expect_mission_criteria(run);
}

TEST(SlamLoop, SickGeometry180DegreesAnd8Metres) {
  // The real logs' scanner: 181 beams over 180 degrees, 8 m reach, so nothing behind.
  ScanSpec spec = ScanSpec::sick180();
  spec.noise_sigma_m = 0.01;
  spec.dropout_probability = 0.02;
  const LoopRun run = fly_loop(test::ring_world(), spec, 25, 1.0, std::getenv("ICAM_SLAM_VERBOSE") != nullptr, 0.1);
  report("ring loop, SICK 180 deg 8 m, speed +-10%", run);
  // Looking forward only, with 8 m of reach, the vehicle flies stretches where nothing
  // measures the position along the corridor; walls first seen there keep that drift, so
  // the map's worst lines are held to looser bounds than with the 270 deg, 30 m Hokuyo.
  EXPECT_GT(run.unconstrained_steps, 50);
  EXPECT_LE(run.heading_rms_deg, 1.0);
  EXPECT_LE(run.final_error_m, 0.15);
  EXPECT_EQ(run.quality.double_lines, 0);
  EXPECT_LE(run.quality.mean_error_m, 0.05);
  EXPECT_LE(run.quality.max_error_m, 0.25);
  EXPECT_GE(run.quality.within_10cm, 0.75);
}

TEST(SlamLoop, ClutterAndUnevenSpeedWithTheLongRangeScanner) {
  // Cabinets and boxes along the walls, speed +-30 %, 20 mm noise, 5 % dropouts.
  World w = test::ring_world();
  w.add_box(3.0, -2.0, 3.6, -1.6);
  w.add_box(6.0, 1.5, 7.2, 2.0);
  w.add_box(12.4, 3.0, 13.0, 4.5);
  w.add_box(-2.0, 4.0, -1.5, 4.8);
  w.add(5.0, 8.6, 5.6, 8.9);  // a slanted chair back
  ScanSpec spec;
  spec.noise_sigma_m = 0.02;
  spec.dropout_probability = 0.05;
  const LoopRun run = fly_loop(w, spec, 24, 1.0, false, 0.3);
  report("ring loop with clutter, speed +-30%", run);
  EXPECT_LE(run.heading_rms_deg, 1.0);
  EXPECT_LE(run.final_error_m, 0.15);
  EXPECT_EQ(run.quality.double_lines, 0);
  // Against the walls and the furniture (the map holds both).
  EXPECT_LE(run.quality.mean_error_m, 0.05);
  EXPECT_LE(run.quality.max_error_m, 0.15);
  EXPECT_GE(run.quality.within_10cm, 0.95);
}

}  // namespace
}  // namespace icam::slam
