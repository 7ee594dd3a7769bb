// The real logs replayed and scored: regression guards on the errors measured when this was
// written (rig/replay/README.md, "Results"), with a small margin. A change to the SLAM, the
// heading or the replay that makes a real building worse fails here.
#include "rig/replay/replay_outputs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "rig/replay/gz_file.h"

namespace rig::replay {
namespace {

const std::string kDir = std::string(ICAM_SHARED_DIR) + "/datasets/kuemmerle2009/";

// Measured (README) + margin.
// Without odometry: the scans' own turn (heading) and move (scan odometry by ICP, coasting 2 s
// over scans that do not measure an axis) as the prior.
// The mean is chaotic in the parameters: one scan_icp.* parameter away from its default it is
// 0.15-0.41 m (rig/replay/README.md, "Scan odometry by ICP: the landscape"); a change that
// moves it past the guard may be that landscape, not a regression: check the <= 2 s relations.
constexpr double kAcesTransMax_m = 0.09;  // measured 0.079 with ICP's rotation in the heading (0.111 without it; 0.151 without loop closing; histograms 0.320, 0.502 without coasting, 1.157 before scan odometry)
constexpr double kAcesMedianMax_m = 0.045;  // measured 0.036 (0.040, 0.039; histograms 0.050, 0.054, 0.234)
constexpr double kAcesRotMax_deg = 1.2;  // measured 1.08 with ICP's rotation in the heading (1.37 without, 3.70 before the measured turn)
// Loop closing (on in real_log_options, 8 m search; README "Loop closing"): the corrected
// keyframe trajectory (the benchmark's convention) and the poses as estimated at the time.
// With ICP's scan odometry it closes 4 loops and is a gain over off at every neighbouring
// parameter (0.103-0.136 m against 0.151 m); the corrected trajectory is about the online one.
constexpr double kAcesLoopOnlineMax_m = 0.09;     // measured 0.078 (0.108 without ICP's rotation in the heading, 0.151 without loop closing)
constexpr double kCsailTransMax_m = 2.3;  // measured 1.992 (2.061 without ICP's rotation in the heading, the same without loop closing; histograms 2.103, 1.993 without coasting, 2.532)
constexpr double kCsailMedianMax_m = 0.035;  // measured 0.030 (histograms 0.036, 0.037, 0.191)
// Measured 9.62 with ICP's rotation in the heading (8.27 without, 16.62 before the measured
// turn): the relations <= 2 s improve (1.54 -> 1.38 deg), the 126 over 20 s are lost either
// way (64 / 78 deg: the heading slips among CSAIL's wall families without odometry).
constexpr double kCsailRotMax_deg = 10.0;
// With odometry its yaw change is a vehicle-motion prediction (odometry_heading_as_motion).
constexpr double kAcesOdoHeadingTransMax_m = 0.41;  // heading prior only: measured 0.371 (0.538 without loop closing, 0.429 as continuity)
// The odometry's heading with the laser odometry's position (a gyro and the laser, the UAV's
// sensors): measured 0.059 (0.064 without loop closing; the scans' own heading: 0.111).
constexpr double kAcesGyroLaserTransMax_m = 0.07;
constexpr double kAcesOdoRotMax_deg = 0.9;  // measured 0.82 (heading prior, with or without position prior)
constexpr double kAcesOdoTransMax_m = 0.075;  // heading + position prior: measured 0.066 (0.108 without loop closing)
constexpr double kAcesOdoMedianMax_m = 0.045;  // measured 0.036 (0.037)
// MIT CSAIL with the odometry prior: read as continuity the heading re-locked onto other
// wall families (rot 15.5°, 4.591 m); as vehicle motion it does not.
constexpr double kCsailOdoTransMax_m = 1.05;  // measured 0.954 (1.496 without loop closing)
constexpr double kCsailOdoMedianMax_m = 0.045;  // measured 0.042 (0.039)
constexpr double kCsailOdoRotMax_deg = 3.2;  // measured 2.78

TEST(ReplayAces, WithoutOdometryStaysAtOrBelowTheMeasuredError) {
  const ReplayRun run = run_replay(kDir + "aces.from-bag.clf.gz", kDir + "aces.relations", real_log_options(), false);
  EXPECT_TRUE(run.log.errors.empty());
  EXPECT_EQ(run.log.scans.size(), 7374u);
  EXPECT_TRUE(run.relation_errors.empty());
  ASSERT_TRUE(run.result.started);
  EXPECT_FALSE(run.result.nominal_clock);
  EXPECT_EQ(run.result.slam_steps, 7374u);
  EXPECT_FALSE(run.result.map_full);
  ASSERT_TRUE(run.score);
  EXPECT_EQ(run.score->relations, 1279u);
  EXPECT_DOUBLE_EQ(run.score->relations_covered, 1.0);
  ASSERT_TRUE(run.score->trans_error_mean_m);
  EXPECT_LE(*run.score->trans_error_mean_m, kAcesTransMax_m);
  EXPECT_LE(*run.score->trans_error_median_m, kAcesMedianMax_m);
  EXPECT_LE(*run.score->rot_error_mean_deg, kAcesRotMax_deg);
  // The scans measured the move on most steps (the rest: the SLAM's own prediction).
  EXPECT_GT(run.result.scan_odometry_x, run.result.slam_steps * 8 / 10);
  EXPECT_GT(run.result.scan_odometry_y, run.result.slam_steps * 8 / 10);
  // ... some of them from the velocity measured just before (coasting).
  EXPECT_GT(run.result.scan_odometry_coasted_x + run.result.scan_odometry_coasted_y, 0u);
  EXPECT_LT(run.result.scan_odometry_coasted_x, run.result.scan_odometry_x / 5);
  // ICP's reference is a keyframe, replaced as the robot moves or turns (measured 917 of the
  // 7,374 scans before ICP's rotation in the heading, 825 with it: stops and slow stretches keep
  // theirs), rarely short of matches (measured 29, 15).
  EXPECT_GT(run.result.scan_icp_keyframes, run.result.slam_steps / 20);
  EXPECT_LT(run.result.scan_icp_keyframes, run.result.slam_steps / 4);
  EXPECT_LT(run.result.scan_icp_too_few_matches, run.result.slam_steps / 100);
  EXPECT_GT(run.result.scan_icp_too_few_matches, 0u);  // counted on every ICP path (measured 15)
}

TEST(ReplayAces, WithLoopClosingWithoutOdometryBeatsTheRunWithout) {
  const ReplayOptions o = real_log_options();
  EXPECT_TRUE(o.slam.loop_closing);  // on for real logs (README, "Loop closing")
  ReplayOptions off = o;
  set_param(off, "slam.loop_closing", 0);
  const ReplayRun run = run_replay(kDir + "aces.from-bag.clf.gz", kDir + "aces.relations", o, false);
  const ReplayRun without = run_replay(kDir + "aces.from-bag.clf.gz", kDir + "aces.relations", off, false);
  ASSERT_TRUE(run.result.corrected);
  ASSERT_TRUE(run.score && run.score_online && without.score);
  ASSERT_TRUE(run.score->trans_error_mean_m && run.score_online->trans_error_mean_m && without.score->trans_error_mean_m);
  EXPECT_GE(run.result.loops_closed, 1u);
  EXPECT_GT(run.result.lines_backcorrected, 0u);
  // The chain covers the whole log at its fixed capacity.
  EXPECT_GE(run.result.keyframes_thinned, 1u);
  EXPECT_LE(*run.score_online->trans_error_mean_m, kAcesLoopOnlineMax_m);
  // Both what the SLAM knew at the time and the corrected trajectory beat the SLAM without
  // loop closing (measured 0.108 / 0.111 against 0.151 m).
  EXPECT_LT(*run.score_online->trans_error_mean_m, 0.9 * *without.score->trans_error_mean_m);
  EXPECT_LT(*run.score->trans_error_mean_m, 0.9 * *without.score->trans_error_mean_m);
  EXPECT_DOUBLE_EQ(run.score->relations_covered, 1.0);
}

// With the logged odometry (the per-scan motion as good as it gets), loop closing is a clear
// gain on both logs: the revisits' relations carry most of the mean, and the closures put them
// right (ACES 0.108 -> 0.066 m, CSAIL 1.496 -> 0.954 m), the corrected trajectory at or below
// the online one.
TEST(ReplayRealLogs, WithOdometryLoopClosingIsAClearGainOnBothLogs) {
  for (const char* name : {"aces", "mit-csail"}) {
    const std::string log = kDir + name + (std::string(name) == "aces" ? ".from-bag.clf.gz" : ".clf.gz");
    ReplayOptions on = real_log_options();
    on.use_odometry = true;
    ReplayOptions off = on;
    set_param(off, "slam.loop_closing", 0);
    const ReplayRun a = run_replay(log, kDir + name + ".relations", on, false);
    const ReplayRun b = run_replay(log, kDir + name + ".relations", off, false);
    ASSERT_TRUE(a.score && a.score->trans_error_mean_m && a.score_online && a.score_online->trans_error_mean_m) << name;
    ASSERT_TRUE(b.score && b.score->trans_error_mean_m) << name;
    EXPECT_GE(a.result.loops_closed, 2u) << name;
    EXPECT_EQ(b.result.loops_closed, 0u) << name;
    EXPECT_LT(*a.score->trans_error_mean_m, 0.75 * *b.score->trans_error_mean_m) << name;
    EXPECT_LE(*a.score->trans_error_mean_m, *a.score_online->trans_error_mean_m) << name;
  }
}

TEST(ReplayCsail, WithoutOdometryStaysAtOrBelowTheMeasuredError) {
  const ReplayRun run = run_replay(kDir + "mit-csail.clf.gz", kDir + "mit-csail.relations", real_log_options(), false);
  ASSERT_TRUE(run.score && run.score->trans_error_mean_m);
  EXPECT_DOUBLE_EQ(run.score->relations_covered, 1.0);
  EXPECT_LE(*run.score->trans_error_mean_m, kCsailTransMax_m);
  EXPECT_LE(*run.score->trans_error_median_m, kCsailMedianMax_m);
  EXPECT_LE(*run.score->rot_error_mean_deg, kCsailRotMax_deg);
}

TEST(ReplayAces, WithOdometryHeadingPriorOnlyStaysAtOrBelowTheMeasuredError) {
  ReplayOptions o = real_log_options();
  o.use_odometry = true;
  o.odometry_position_prior = false;
  const ReplayRun run = run_replay(kDir + "aces.from-bag.clf.gz", kDir + "aces.relations", o, false);
  ASSERT_TRUE(run.score && run.score->trans_error_mean_m);
  EXPECT_DOUBLE_EQ(run.score->relations_covered, 1.0);
  EXPECT_LE(*run.score->trans_error_mean_m, kAcesOdoHeadingTransMax_m);
  EXPECT_LE(*run.score->rot_error_mean_deg, kAcesOdoRotMax_deg);
}

TEST(ReplayAces, WithTheOdometrysHeadingAndTheLaserOdometrysPositionStaysAtOrBelowTheMeasuredError) {
  ReplayOptions o = real_log_options();
  o.use_odometry = true;
  o.odometry_position_prior = false;
  o.scan_odometry_with_odometry_heading = true;
  const ReplayRun run = run_replay(kDir + "aces.from-bag.clf.gz", kDir + "aces.relations", o, false);
  ASSERT_TRUE(run.score && run.score->trans_error_mean_m);
  EXPECT_DOUBLE_EQ(run.score->relations_covered, 1.0);
  EXPECT_GT(run.result.scan_odometry_x, run.result.slam_steps / 2);  // the laser gives the position
  EXPECT_LE(*run.score->trans_error_mean_m, kAcesGyroLaserTransMax_m);
  EXPECT_LE(*run.score->rot_error_mean_deg, kAcesOdoRotMax_deg);
  // Better than either half: the odometry's heading alone, the scans' heading with the laser.
  EXPECT_LT(*run.score->trans_error_mean_m, kAcesOdoHeadingTransMax_m);
  EXPECT_LT(*run.score->trans_error_mean_m, kAcesTransMax_m);
}

TEST(ReplayAces, WithOdometryPositionPriorStaysAtOrBelowTheMeasuredError) {
  ReplayOptions o = real_log_options();
  o.use_odometry = true;
  ASSERT_TRUE(o.odometry_position_prior);  // what --odometry does
  ASSERT_TRUE(o.track_rotation && o.scan_odometry);  // ... and with odometry both stand down
  const ReplayRun run = run_replay(kDir + "aces.from-bag.clf.gz", kDir + "aces.relations", o, false);
  EXPECT_EQ(run.result.scan_odometry_x + run.result.scan_odometry_y, 0u);
  ASSERT_TRUE(run.score && run.score->trans_error_mean_m);
  EXPECT_DOUBLE_EQ(run.score->relations_covered, 1.0);
  EXPECT_LE(*run.score->trans_error_mean_m, kAcesOdoTransMax_m);
  EXPECT_LE(*run.score->trans_error_median_m, kAcesOdoMedianMax_m);
  EXPECT_LE(*run.score->rot_error_mean_deg, kAcesOdoRotMax_deg);
}

TEST(ReplayCsail, WithOdometryPositionPriorStaysAtOrBelowTheMeasuredError) {
  ReplayOptions o = real_log_options();
  o.use_odometry = true;
  ASSERT_TRUE(o.odometry_heading_as_motion);  // what --odometry does
  const ReplayRun run = run_replay(kDir + "mit-csail.clf.gz", kDir + "mit-csail.relations", o, false);
  EXPECT_TRUE(run.log.errors.empty());
  EXPECT_EQ(run.result.slam_steps, 1988u);
  ASSERT_TRUE(run.score && run.score->trans_error_mean_m);
  EXPECT_EQ(run.score->relations, 1172u);
  EXPECT_DOUBLE_EQ(run.score->relations_covered, 1.0);
  EXPECT_LE(*run.score->trans_error_mean_m, kCsailOdoTransMax_m);
  EXPECT_LE(*run.score->trans_error_median_m, kCsailOdoMedianMax_m);
  EXPECT_LE(*run.score->rot_error_mean_deg, kCsailOdoRotMax_deg);
}

// More information must not make it worse: on both logs --odometry is at or below the run
// without it, in translation and rotation.
TEST(ReplayRealLogs, OdometryIsNeverWorseThanWithout) {
  for (const char* name : {"aces", "mit-csail"}) {
    const std::string log = kDir + name + (std::string(name) == "aces" ? ".from-bag.clf.gz" : ".clf.gz");
    ReplayOptions with = real_log_options();
    with.use_odometry = true;
    const ReplayRun a = run_replay(log, kDir + name + ".relations", real_log_options(), false);
    const ReplayRun b = run_replay(log, kDir + name + ".relations", with, false);
    ASSERT_TRUE(a.score && a.score->trans_error_mean_m && b.score && b.score->trans_error_mean_m) << name;
    EXPECT_LE(*b.score->trans_error_mean_m, *a.score->trans_error_mean_m) << name;
    EXPECT_LE(*b.score->rot_error_mean_deg, *a.score->rot_error_mean_deg) << name;
  }
}

// The defect the vehicle-motion reading fixes: the odometry's yaw change read as continuity
// lets a peak up to max_yaw_change_rad away capture the heading (CSAIL: walls at many angles).
TEST(ReplayCsail, OdometryReadAsContinuityReLocksOntoOtherWalls) {
  ReplayOptions o = real_log_options();
  o.use_odometry = true;
  o.odometry_heading_as_motion = false;
  const ReplayRun run = run_replay(kDir + "mit-csail.clf.gz", kDir + "mit-csail.relations", o, false);
  ASSERT_TRUE(run.score && run.score->rot_error_mean_deg);
  EXPECT_GT(*run.score->rot_error_mean_deg, 3.0 * kCsailOdoRotMax_deg);  // measured 15.5 deg
}

// The infinite corridor (GMapping keyframes about 1 m apart on a nominal 1 s clock): the
// longest straight run of the reference path (155.2 m) must not collapse. Scan odometry
// coasting over the keyframes that see nothing across the corridor: 48.7 -> 78.2 m; by ICP
// from the histograms' move (keyframes 1 m apart, beyond ICP's gate from zero motion) 87.6 m.
TEST(ReplayInfiniteCorridor, TheLongStraightRunDoesNotCollapse) {
  const std::string log = std::string(ICAM_SHARED_DIR) + "/datasets/radish-corrected/infinite-corridor-corrected.log.gz";
  const ReplayRun run = run_replay(log, std::nullopt, real_log_options(), true);
  ASSERT_TRUE(run.result.started);
  EXPECT_TRUE(run.result.nominal_clock);
  ASSERT_TRUE(run.reference);
  EXPECT_NEAR(run.reference->run.reference_length_m, 155.2, 0.1);
  EXPECT_GE(run.reference->length_ratio, 0.52);  // measured 0.564 (87.6 m; histograms 0.504)
}

TEST(ReplayAces, WritesTheReportWithTheContractedMetrics) {
  const ReplayRun run = run_replay(kDir + "aces.from-bag.clf.gz", kDir + "aces.relations", real_log_options(), false);
  const std::filesystem::path dir = std::filesystem::path(ICAM_BINARY_DIR) / "replay_test_out";
  std::filesystem::remove_all(dir);
  write_replay_outputs(dir, run);
  std::ifstream in(dir / "report.json");
  const auto j = nlohmann::json::parse(in);
  const auto& m = j.at("metrics");
  EXPECT_DOUBLE_EQ(m.at("trans_error_mean_m").get<double>(), *run.score->trans_error_mean_m);
  EXPECT_DOUBLE_EQ(m.at("trans_error_std_m").get<double>(), *run.score->trans_error_std_m);
  EXPECT_DOUBLE_EQ(m.at("rot_error_mean_deg").get<double>(), *run.score->rot_error_mean_deg);
  EXPECT_DOUBLE_EQ(m.at("relations_covered").get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(m.at("trans_error_median_m").get<double>(), *run.score->trans_error_median_m);
  EXPECT_FALSE(j.at("odometry_position_prior").get<bool>());
  EXPECT_EQ(m.at("scans").get<int>(), 7374);
  EXPECT_EQ(m.at("slam_steps").get<int>(), 7374);
  EXPECT_EQ(m.at("map_lines").get<std::size_t>(), run.result.map.size());
  EXPECT_TRUE(m.at("run_time_s").is_number());
  // The spans apart: every scored relation in one bin, the shares summing to one.
  const auto& bins = m.at("by_span");
  ASSERT_EQ(bins.size(), 3u);
  std::size_t in_bins = 0;
  double shares = 0.0;
  for (const auto& b : bins) {
    in_bins += b.at("relations_scored").get<std::size_t>();
    shares += b.at("share_of_trans_error").get<double>();
  }
  EXPECT_EQ(in_bins, run.score->covered);
  EXPECT_NEAR(shares, 1.0, 1e-9);
  EXPECT_TRUE(bins.back().at("max_span_s").is_null());
  // One row per scored relation, after the header.
  std::ifstream rel(dir / "relations.csv");
  std::size_t rows = 0;
  for (std::string row; std::getline(rel, row);) ++rows;
  EXPECT_EQ(rows, run.score->covered + 1);
  std::ifstream svg(dir / "map.svg");
  const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("id=\"map\""), std::string::npos);
  EXPECT_NE(text.find("id=\"estimated-path\""), std::string::npos);
}

// One FLASER line of a robot at the origin of a 6 m x 5 m room, turned by yaw_deg, its n
// beams laid out at -90° + i·180°/(n-1); beam `blind` reads 50.00 m (the SICK's no return).
std::string room_scan(int n, double yaw_deg, double t_s, int blind) {
  const double yaw = yaw_deg * M_PI / 180.0;
  std::string line = "FLASER " + std::to_string(n);
  for (int i = 0; i < n; ++i) {
    const double phi = yaw - M_PI / 2 + i * M_PI / (n - 1);
    const double c = std::cos(phi), s = std::sin(phi);
    double r = 1e9;
    if (c > 1e-9) r = std::min(r, 3.0 / c);
    if (c < -1e-9) r = std::min(r, -3.0 / c);
    if (s > 1e-9) r = std::min(r, 2.5 / s);
    if (s < -1e-9) r = std::min(r, -2.5 / s);
    char b[32];
    std::snprintf(b, sizeof b, " %.3f", i == blind ? 50.0 : r);
    line += b;
  }
  char tail[96];
  std::snprintf(tail, sizeof tail, " 0 0 0 0 0 0 %.3f h %.3f\n", t_s, t_s);
  return line + tail;
}

TEST(ReplayGeometry, TheFirstScanPutsTheRoomOnTheAxesAndNoReturnsAreDropped) {
  const CarmenLog log = parse_carmen(room_scan(181, 12.0, 1.0, 7) + room_scan(181, 12.0, 1.2, 8));
  ASSERT_EQ(log.scans.size(), 2u);
  const ReplayResult r = replay_offline(log, real_log_options());
  ASSERT_TRUE(r.started);
  EXPECT_EQ(r.start_scan, 0u);
  EXPECT_EQ(r.beams, 362u);
  EXPECT_EQ(r.beams_no_return, 2u);
  // The world frame is the first scan's frame turned onto the walls: the robot's yaw in it is
  // its yaw in the room.
  EXPECT_NEAR(r.initial_yaw_rad * 180.0 / M_PI, 12.0, 0.3);
  ASSERT_EQ(r.estimates.size(), 2u);
  EXPECT_NEAR(r.estimates[1].pose.yaw_rad * 180.0 / M_PI, 12.0, 0.3);
  // Standing still: the second scan puts the robot where the first one did.
  EXPECT_NEAR(r.estimates[1].pose.x_m, 0.0, 0.02);
  EXPECT_NEAR(r.estimates[1].pose.y_m, 0.0, 0.02);
}

TEST(ReplayGeometry, ClassicSpacingOnAFullSpanScanBendsTheWalls) {
  // Read with 180°/n instead of 180°/(n-1), beam i is placed i·180°/(n(n-1)) short of its true
  // direction: up to a whole beam step at the end, so the walls' directions disagree and the
  // heading is off (the datasets README's "half-degree difference").
  const CarmenLog log = parse_carmen(room_scan(61, 12.0, 1.0, -1) + room_scan(61, 12.0, 1.2, -1));
  ReplayOptions full = real_log_options();
  ReplayOptions classic = full;
  classic.spacing = BeamSpacing::kClassicCarmen;
  const ReplayResult a = replay_offline(log, full);
  const ReplayResult b = replay_offline(log, classic);
  ASSERT_TRUE(a.started);
  ASSERT_TRUE(b.started);
  EXPECT_NEAR(a.initial_yaw_rad * 180.0 / M_PI, 12.0, 0.3);
  EXPECT_GT(std::abs(b.initial_yaw_rad * 180.0 / M_PI - 12.0), 0.5);
}

TEST(ReplayFiles, AMissingLogIsAReadError) {
  EXPECT_THROW(run_replay("/nonexistent/log.clf.gz", std::nullopt, real_log_options(), false), LogReadError);
}

}  // namespace
}  // namespace rig::replay
