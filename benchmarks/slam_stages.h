// One scan through the SLAM board's per-scan work, each part measured by a probe:
// the heading estimator, OrthoSlam::step as the board calls it, and the SLAM's stages
// called one by one from outside (target/slam has no timing hook inside step(), so the
// stages are re-run on the same inputs: preprocess, clustering, split-and-merge, the
// orthogonal fit, the two per-axis motion estimates against the map as it was before the
// step, and the map update with the step's pose on a copy of that map).
//
// The probe gets begin(stage) / end(stage) around exactly the measured call: a clock in the
// Google Benchmark, callgrind's collection toggle in the instruction counter.
#pragma once
#include <cstdint>

#include "target/heading/heading_estimator.h"
#include "target/slam/ortho_slam.h"

namespace icam::bench {

enum class Stage : uint8_t {
  kHeading,
  kPreprocess,
  kClustering,
  kSplitMerge,
  kOrthogonalFit,
  kMotionEstimate,
  kLineMap,
  kStep,  // OrthoSlam::step, stages 2-7 as the board runs them
  kCount,
};
constexpr int kStageCount = static_cast<int>(Stage::kCount);
const char* stage_name(Stage s);

class StageRunner {
 public:
  StageRunner();
  void reset();

  // One scan: the heading, the stages one by one, then OrthoSlam::step (which moves the
  // pose and the map on). The line-map stage runs only when update_map.
  template <typename Probe>
  void run(const slam::Scan& scan, uint32_t now_ms, bool update_map, Probe& probe);

  const slam::OrthoSlam& slam() const { return slam_; }
  const slam::StepResult& last() const { return last_; }

 private:
  // One scan buffer used in turn by the heading and the SLAM, as on the board (full
  // resolution here: the lap's 271 values fit either way).
  heading::HeadingStorage<slam::kFullScanPoints> scan_scratch_;
  heading::HeadingEstimator heading_;
  slam::OrthoSlam slam_;
  slam::SlamParams params_;
  // The mirror's scratch (same capacities as OrthoSlam's).
  slam::OwnedScanPoints<> points_;
  slam::Clusters clusters_;
  slam::ScanLines lines_;
  slam::OrthoLines ortho_;
  slam::Candidates candidates_;
  slam::LineMap map_copy_;
  slam::StepResult last_;
  uint32_t last_ms_ = 0;
  bool has_last_ = false;
};

template <typename Probe>
void StageRunner::run(const slam::Scan& scan, uint32_t now_ms, bool update_map, Probe& probe) {
  using slam::Axis;
  probe.begin(Stage::kHeading);
  const heading::HeadingResult h = heading_.update(scan);
  probe.end(Stage::kHeading);
  const float yaw = h.yaw_rad;

  probe.begin(Stage::kPreprocess);
  slam::preprocess(scan, yaw, params_, points_);
  probe.end(Stage::kPreprocess);
  probe.begin(Stage::kClustering);
  slam::cluster_points(points_, params_, clusters_);
  probe.end(Stage::kClustering);
  probe.begin(Stage::kSplitMerge);
  slam::split_and_merge(points_, clusters_, params_, lines_);
  probe.end(Stage::kSplitMerge);
  probe.begin(Stage::kOrthogonalFit);
  slam::orthogonal_fit(points_, lines_, params_, ortho_);
  probe.end(Stage::kOrthogonalFit);

  // The motion estimate's queries as OrthoSlam builds them (constant-velocity prediction;
  // the bound without the unmeasured-time growth, which OrthoSlam keeps private: the bound
  // changes how many candidates survive, not the work of generating them).
  const slam::Pose2 pose = slam_.pose();
  float dt_s = 0.0f;
  if (has_last_) dt_s = static_cast<float>(now_ms - last_ms_) * 0.001f;
  const float px = pose.x_m + slam_.velocity_x_mps() * dt_s;
  const float py = pose.y_m + slam_.velocity_y_mps() * dt_s;
  float bound = params_.max_speed_mps * dt_s + params_.match_margin_m;
  if (bound > params_.max_search_m) bound = params_.max_search_m;
  slam::AxisQuery qy{Axis::kX, pose.y_m, py, px, bound};
  slam::AxisQuery qx{Axis::kY, pose.x_m, px, py, bound};
  const slam::LineMap& map = slam_.map();
  probe.begin(Stage::kMotionEstimate);
  const slam::AxisEstimate ey = slam::estimate_axis(qy, ortho_, map.data(), map.size(), params_, candidates_);
  const slam::AxisEstimate ex = slam::estimate_axis(qx, ortho_, map.data(), map.size(), params_, candidates_);
  probe.end(Stage::kMotionEstimate);
  (void)ex;
  (void)ey;

  if (update_map) map_copy_ = map;  // the map before the step, for the line-map stage

  probe.begin(Stage::kStep);
  last_ = slam_.step(scan, yaw, now_ms, update_map);
  probe.end(Stage::kStep);
  last_ms_ = now_ms;
  has_last_ = true;

  if (update_map) {
    // Step 7 as OrthoSlam does it, with the step's pose, on the copy of the map.
    const slam::Pose2 p = last_.pose;
    probe.begin(Stage::kLineMap);
    map_copy_.begin_update();
    for (const slam::OrthoLine& o : ortho_) {
      slam::MapLine m;
      m.axis = o.axis;
      const float across = o.axis == Axis::kX ? p.y_m : p.x_m;
      const float along = o.axis == Axis::kX ? p.x_m : p.y_m;
      m.offset_m = o.offset_m + across;
      m.from_m = o.from_m + along;
      m.to_m = o.to_m + along;
      m.points = o.points;
      const bool along_measured = o.axis == Axis::kX ? last_.x_constrained : last_.y_constrained;
      map_copy_.integrate(m, params_, along_measured || params_.extend_when_unmeasured);
    }
    map_copy_.optimise(params_);
    probe.end(Stage::kLineMap);
  }
}

}  // namespace icam::bench
