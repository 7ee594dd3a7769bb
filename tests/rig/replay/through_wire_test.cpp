// ACES through the wire: `benchrig replay --through-wire` as a user runs it (benchrig spawns
// icam-host over ptys, lockstep), scored from report.json. Regression guards on what was
// measured when this was written (rig/replay/README.md "Through the wire"), with a margin,
// and the byte path's own checks: every pose the board sent matched to the sweep it came
// from, no telemetry frame lost, the ground station's map in sync with the board's.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

const std::string kDir = std::string(ICAM_SHARED_DIR) + "/datasets/kuemmerle2009/";

// Measured 2026-12-13 (README) + margin.
// The board runs the replay's parameters, loop closing on (8 m search): scored are its online
// poses (it sends no keyframes).
constexpr double kTransMax_m = 0.97;         // measured 0.881 (scans the board used; 1.241 without loop closing)
constexpr double kMedianMax_m = 0.26;        // measured 0.245 (0.238)
constexpr double kRotMax_deg = 5.8;          // measured 5.33
constexpr double kCoveredMin = 0.72;         // measured 0.734: the board takes 5 scans/s of a 5.4/s log
constexpr double kInterpTransMax_m = 1.02;   // measured 0.931 (interpolated at every scan; 1.362)
constexpr std::size_t kShownMin = 6000;      // measured 6093 of 7374
// The first 1500 scans with --odometry (the IMU yaw is the odometry heading).
// With loop closing the first 1500 scans are worse through the wire (offline they are the
// same to the millimetre with it on or off: 0.048 m); not understood yet (rig/replay/README.md).
constexpr double kOdoTransMax_m = 0.30;      // measured 0.266 (0.203 without loop closing)
constexpr double kOdoRotMax_deg = 0.7;       // measured 0.60
// UTM-30LX steps are 0.25°: a 180/179° beam is never more than half a step off.
constexpr double kStepErrorMax_deg = 0.125;

nlohmann::json run_wire(const std::string& name, const std::string& extra) {
  const fs::path out = fs::path(ICAM_BINARY_DIR) / "replay_wire_runs" / name;
  fs::remove_all(out);
  const std::string cmd = std::string(ICAM_BINARY_DIR) + "/rig/cli/benchrig replay " + kDir + "aces.from-bag.clf.gz --relations " +
                          kDir + "aces.relations --through-wire --quiet " + extra + " --out " + out.string();
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd;
  std::ifstream in(out / "report.json");
  EXPECT_TRUE(in.good()) << out;
  EXPECT_TRUE(fs::exists(out / "map.svg"));
  return nlohmann::json::parse(in);
}

void expect_clean_byte_path(const nlohmann::json& j) {
  const auto& w = j.at("wire");
  EXPECT_EQ(j.at("mode"), "through-wire");
  EXPECT_EQ(w.at("poses_unmatched"), 0);
  EXPECT_EQ(w.at("poses_duplicate"), 0);
  EXPECT_EQ(w.at("telemetry_frame_errors"), 0);
  EXPECT_TRUE(w.at("map_in_sync").get<bool>());
  EXPECT_EQ(w.at("step_map").at("beams_lost"), 0);
  EXPECT_EQ(w.at("scans_with_other_beam_count"), 0);
  EXPECT_LT(w.at("step_map").at("angle_error_max_deg").get<double>(), kStepErrorMax_deg);
  // Every pose the board sent is one of a scan it was shown.
  EXPECT_EQ(w.at("poses_matched"), j.at("metrics").at("slam_steps"));
  EXPECT_LE(w.at("poses_matched").get<std::size_t>(), w.at("logged_scans_shown").get<std::size_t>());
}

TEST(ReplayAcesThroughWire, WithoutOdometryStaysAtOrBelowTheMeasuredError) {
  const nlohmann::json j = run_wire("aces", "");
  expect_clean_byte_path(j);
  const auto& m = j.at("metrics");
  EXPECT_LE(m.at("trans_error_mean_m").get<double>(), kTransMax_m);
  EXPECT_LE(m.at("trans_error_median_m").get<double>(), kMedianMax_m);
  EXPECT_LE(m.at("rot_error_mean_deg").get<double>(), kRotMax_deg);
  EXPECT_GE(m.at("relations_covered").get<double>(), kCoveredMin);
  EXPECT_LE(m.at("interpolated").at("trans_error_mean_m").get<double>(), kInterpTransMax_m);
  EXPECT_DOUBLE_EQ(m.at("interpolated").at("relations_covered").get<double>(), 1.0);
  EXPECT_GE(j.at("wire").at("logged_scans_shown").get<std::size_t>(), kShownMin);
  EXPECT_EQ(j.at("wire").at("imu_yaw"), "constant 0");
}

TEST(ReplayAcesThroughWire, WithOdometryHeadingOnTheFirst1500Scans) {
  const nlohmann::json j = run_wire("aces-odometry-1500", "--odometry --max-scans 1500");
  expect_clean_byte_path(j);
  const auto& m = j.at("metrics");
  EXPECT_LE(m.at("trans_error_mean_m").get<double>(), kOdoTransMax_m);
  EXPECT_LE(m.at("rot_error_mean_deg").get<double>(), kOdoRotMax_deg);
  EXPECT_EQ(j.at("wire").at("scans_in_range"), 1500);
  EXPECT_EQ(j.at("wire").at("imu_yaw"), "the log's odometry heading");
}

}  // namespace
