// The heading estimator on a real log: the ACES building (Austin), 7,374 scans of a 180
// degree SICK on a wheeled robot, against the published ground-truth relations of
// Kümmerle et al. (2009). The relative yaw between two scan times, estimated from the
// laser alone, is compared with the relation's yaw.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "target/heading/heading_estimator.h"
#include "tests/target/slam/carmen_log.h"

namespace icam::heading {
namespace {

using icam::slam::test::LogScan;
using icam::slam::test::read_carmen_flaser;
using icam::slam::test::read_relations;
using icam::slam::test::Relation;

constexpr double kPi = 3.14159265358979;

icam::slam::Scan scan_of(const LogScan& s) {
  icam::slam::Scan scan;
  scan.range_mm = s.range_mm.data();
  scan.count = static_cast<uint16_t>(s.range_mm.size());
  scan.angle_first_rad = static_cast<float>(-kPi / 2);
  scan.angle_step_rad = static_cast<float>(kPi / (s.range_mm.size() - 1));
  scan.range_min_mm = 20;
  scan.range_max_mm = 60000;
  return scan;
}

struct RelationErrors {
  double rms_deg = 0.0;
  double median_deg = 0.0;
  double p95_deg = 0.0;
  int used = 0;
  // Relations whose two scans both had a heading measurement (not a prediction).
  double measured_rms_deg = 0.0;
  int measured = 0;
  int invalid_scans = 0;
};

// Runs the estimator over the log (with odometry's yaw change as the prediction when
// use_odometry) and scores it on the relations.
RelationErrors run_log(const std::vector<LogScan>& log, const std::vector<Relation>& rel,
                       bool use_odometry,
                       PredictionSource source = PredictionSource::kContinuity) {
  StandaloneHeadingEstimator<> est;
  std::vector<double> yaw(log.size());
  std::vector<bool> valid(log.size());
  RelationErrors out;
  for (size_t i = 0; i < log.size(); ++i) {
    const icam::slam::Scan scan = scan_of(log[i]);
    if (i == 0) est.reset(static_cast<float>(log[0].odom_theta));
    HeadingResult r;
    if (use_odometry && i > 0) {
      const double d = std::remainder(log[i].odom_theta - log[i - 1].odom_theta, 2 * kPi);
      r = est.update(scan, est.yaw_rad() + static_cast<float>(d), source);
    } else {
      r = est.update(scan);
    }
    if (!r.valid) ++out.invalid_scans;
    yaw[i] = r.yaw_rad;
    valid[i] = r.valid;
  }
  auto index_of = [&](double t) -> long {
    auto it = std::lower_bound(log.begin(), log.end(), t - 1e-3,
                               [](const LogScan& s, double v) { return s.stamp_s < v; });
    if (it == log.end() || std::fabs(it->stamp_s - t) > 1e-3) return -1;
    return it - log.begin();
  };
  std::vector<double> errs;
  double measured2 = 0.0;
  for (const Relation& r : rel) {
    const long a = index_of(r.t1), b = index_of(r.t2);
    if (a < 0 || b < 0) continue;
    const double e = std::remainder(yaw[b] - yaw[a] - r.yaw, 2 * kPi) * 180.0 / kPi;
    errs.push_back(std::fabs(e));
    if (valid[a] && valid[b]) {
      measured2 += e * e;
      ++out.measured;
    }
  }
  if (out.measured > 0) out.measured_rms_deg = std::sqrt(measured2 / out.measured);
  out.used = static_cast<int>(errs.size());
  if (errs.empty()) return out;
  double s2 = 0;
  for (double e : errs) s2 += e * e;
  out.rms_deg = std::sqrt(s2 / errs.size());
  std::sort(errs.begin(), errs.end());
  out.p95_deg = errs[errs.size() * 95 / 100];
  out.median_deg = errs[errs.size() / 2];
  return out;
}

const std::string kAces = std::string(ICAM_SHARED_DIR) + "/datasets/kuemmerle2009/aces";

TEST(HeadingRealLog, AcesRelativeYawMatchesTheGroundTruthRelations) {
  const auto log = read_carmen_flaser(kAces + ".from-bag.clf.gz");
  const auto rel = read_relations(kAces + ".relations");
  ASSERT_EQ(log.size(), 7374u) << "the ACES log is missing from " << kAces;
  ASSERT_EQ(rel.size(), 1279u);
  // With wheel odometry's yaw change as the prediction (a gyro's role on the quadrotor):
  // the laser measures, odometry bridges the scans without an orthogonal peak (ACES has
  // slanted corridors, which the orthogonal world model cannot use).
  const RelationErrors odo = run_log(log, rel, true);
  // Laser only: continuity from the previous heading; the robot turns on the spot faster
  // than a quadrotor does, so this is harder.
  const RelationErrors laser = run_log(log, rel, false);
  // Odometry's yaw change declared a vehicle-motion prediction (as the SLAM board declares
  // the IMU's): far peaks held to the drift bound and the confirmation, slanted walls used
  // only where no axis is near the prediction or the axis is that wall read as one.
  const RelationErrors motion = run_log(log, rel, true, PredictionSource::kVehicleMotion);
  for (const auto& [name, e] : {std::pair{"with odometry prediction", odo}, std::pair{"laser only", laser},
                                std::pair{"with odometry as vehicle motion", motion}}) {
    std::printf(
        "ACES heading %s: %d relations, rms %.3f deg, median %.3f deg, 95%% below %.3f deg; "
        "%d relations between measured scans, rms %.3f deg; scans without a measurement %d of %zu\n",
        name, e.used, e.rms_deg, e.median_deg, e.p95_deg, e.measured, e.measured_rms_deg,
        e.invalid_scans, log.size());
  }
  EXPECT_GE(odo.used, 1200);
  EXPECT_LE(odo.median_deg, 0.5);
  EXPECT_LE(odo.p95_deg, 3.5);
  EXPECT_LE(odo.measured_rms_deg, 1.2);
  EXPECT_GE(odo.measured, 900);
  EXPECT_LE(laser.median_deg, 0.6);
  // No worse than the continuity reading of the same prediction (measured: RMS 1.43 deg
  // against 1.56, 95th percentile 3.10 against 3.07).
  EXPECT_LE(motion.median_deg, 0.5);
  EXPECT_LE(motion.p95_deg, 3.5);
  EXPECT_LE(motion.measured_rms_deg, 1.2);
  EXPECT_LE(motion.rms_deg, odo.rms_deg + 0.05);
}

}  // namespace
}  // namespace icam::heading
