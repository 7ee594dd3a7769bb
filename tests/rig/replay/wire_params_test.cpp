// icam-host's --param (target/ports/host/param_overrides): what each name sets, the errors
// for bad text, and that the board accepts every SLAM and heading parameter the replay has,
// so `--through-wire` runs the board on the offline replay's parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "rig/replay/replay.h"
#include "target/ports/host/param_overrides.h"

namespace {

using icam::host::apply_param;
using icam::host::ParamError;

TEST(HostParams, SetsTheNamedFieldInItsUnits) {
  icam::apps::SlamBoardParams p;
  EXPECT_EQ(apply_param("slam.line_min_length_m=0.5", &p), ParamError::kNone);
  EXPECT_FLOAT_EQ(p.slam.line_min_length_m, 0.5f);
  EXPECT_EQ(apply_param("slam.line_min_points=10", &p), ParamError::kNone);
  EXPECT_EQ(p.slam.line_min_points, 10);
  EXPECT_EQ(apply_param("slam.min_incidence_deg=90", &p), ParamError::kNone);
  EXPECT_NEAR(p.slam.min_incidence_rad, M_PI / 2.0, 1e-6);
  EXPECT_EQ(apply_param("heading.track_window_deg=45", &p), ParamError::kNone);
  EXPECT_NEAR(p.heading.track_window_rad, M_PI / 4.0, 1e-6);
  EXPECT_EQ(apply_param("prediction=0", &p), ParamError::kNone);
  EXPECT_EQ(p.slam.prediction, icam::slam::Prediction::kZeroMotion);
  EXPECT_EQ(apply_param("initial_yaw_deg=-180", &p), ParamError::kNone);
  EXPECT_NEAR(p.initial_yaw_rad, -M_PI, 1e-6);
  EXPECT_EQ(apply_param("laser.start_step=180", &p), ParamError::kNone);
  EXPECT_EQ(apply_param("laser.end_step=900", &p), ParamError::kNone);
  EXPECT_EQ(apply_param("laser.cluster=1", &p), ParamError::kNone);
  EXPECT_EQ(p.laser.start_step, 180);
  EXPECT_EQ(p.laser.end_step, 900);
  EXPECT_EQ(p.laser.cluster, 1);
  EXPECT_FALSE(p.heading.track_rotation);  // the UAV's default: its IMU predicts the turn
  EXPECT_EQ(apply_param("heading.track_rotation=1", &p), ParamError::kNone);
  EXPECT_TRUE(p.heading.track_rotation);
  EXPECT_EQ(apply_param("scan_health.frozen_scans=6", &p), ParamError::kNone);
  EXPECT_EQ(p.scan_health.frozen_scans, 6);
  EXPECT_EQ(apply_param("heading.rotation_search_deg=30", &p), ParamError::kNone);
  EXPECT_NEAR(p.heading.rotation_search_rad, M_PI / 6.0, 1e-6);
}

TEST(HostParams, BadTextIsRefusedAndChangesNothing) {
  icam::apps::SlamBoardParams p;
  const icam::apps::SlamBoardParams before = p;
  EXPECT_EQ(apply_param("slam.max_range_used_m", &p), ParamError::kNoEquals);
  EXPECT_EQ(apply_param("slam.max_range_used=3", &p), ParamError::kUnknownName);
  EXPECT_EQ(apply_param("=3", &p), ParamError::kUnknownName);
  EXPECT_EQ(apply_param("slam.max_range_used_m=3m", &p), ParamError::kBadNumber);
  EXPECT_EQ(apply_param("slam.max_range_used_m=", &p), ParamError::kBadNumber);
  EXPECT_EQ(apply_param("slam.max_range_used_m=nan", &p), ParamError::kBadNumber);
  EXPECT_EQ(apply_param("slam.line_min_points=1.5", &p), ParamError::kOutOfRange);
  EXPECT_EQ(apply_param("slam.line_min_points=-1", &p), ParamError::kOutOfRange);
  EXPECT_EQ(apply_param("prediction=2", &p), ParamError::kOutOfRange);
  EXPECT_EQ(apply_param("heading.track_rotation=0.5", &p), ParamError::kOutOfRange);
  EXPECT_EQ(apply_param("scan_health.frozen_scans=0", &p), ParamError::kOutOfRange);
  EXPECT_EQ(apply_param("scan_health.frozen_scans=51", &p), ParamError::kOutOfRange);
  EXPECT_EQ(apply_param("laser.cluster=0", &p), ParamError::kOutOfRange);
  EXPECT_EQ(apply_param("laser.cluster=100", &p), ParamError::kOutOfRange);
  EXPECT_EQ(apply_param("laser.end_step=10000", &p), ParamError::kOutOfRange);
  EXPECT_FLOAT_EQ(p.slam.max_range_used_m, before.slam.max_range_used_m);
  EXPECT_EQ(p.slam.line_min_points, before.slam.line_min_points);
  EXPECT_EQ(p.slam.prediction, before.slam.prediction);
  EXPECT_EQ(p.heading.track_rotation, before.heading.track_rotation);
  EXPECT_EQ(p.scan_health.frozen_scans, before.scan_health.frozen_scans);
  EXPECT_EQ(p.laser.cluster, before.laser.cluster);
  EXPECT_EQ(p.laser.end_step, before.laser.end_step);
}

TEST(HostParams, EveryReplayParameterOfTheBoardIsAccepted) {
  const rig::replay::ReplayOptions o = rig::replay::real_log_options();
  for (const std::string& name : rig::replay::param_names()) {
    if (rig::replay::replay_only_param(name)) continue;  // not the board's
    icam::apps::SlamBoardParams p;
    const std::string text = name + "=" + std::to_string(rig::replay::get_param(o, name));
    EXPECT_EQ(apply_param(text.c_str(), &p), ParamError::kNone) << text;
  }
}

TEST(HostParams, TheReplayOnlyParametersAreTheRigs) {
  EXPECT_TRUE(rig::replay::replay_only_param("heading_rate_gain"));
  EXPECT_TRUE(rig::replay::replay_only_param("track_rotation"));
  EXPECT_TRUE(rig::replay::replay_only_param("scan_odometry.min_quality"));
  EXPECT_TRUE(rig::replay::replay_only_param("odometry_heading_as_motion"));
  EXPECT_FALSE(rig::replay::replay_only_param("heading.rotation_min_quality"));  // the board's measured turn
  EXPECT_FALSE(rig::replay::replay_only_param("heading.track_rotation"));
  EXPECT_FALSE(rig::replay::replay_only_param("slam.max_range_used_m"));
  EXPECT_FALSE(rig::replay::replay_only_param("heading.min_quality"));
}

TEST(HostParams, TheReplayReadsBackWhatItSet) {
  rig::replay::ReplayOptions o;
  rig::replay::set_param(o, "slam.min_incidence_deg", 7.0);
  EXPECT_NEAR(rig::replay::get_param(o, "slam.min_incidence_deg"), 7.0, 1e-5);
  rig::replay::set_param(o, "slam.line_min_points", 12);
  EXPECT_EQ(rig::replay::get_param(o, "slam.line_min_points"), 12.0);
  EXPECT_EQ(rig::replay::get_param(o, "heading.track_rotation"), 0.0);  // the board's default
  rig::replay::set_param(o, "heading.track_rotation", 1);
  EXPECT_EQ(rig::replay::get_param(o, "heading.track_rotation"), 1.0);
  EXPECT_THROW(rig::replay::get_param(o, "slam.nope"), std::invalid_argument);
}

}  // namespace
