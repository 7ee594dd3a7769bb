#include "benchmarks/slam_stages.h"

namespace icam::bench {

const char* stage_name(Stage s) {
  switch (s) {
    case Stage::kHeading: return "heading";
    case Stage::kPreprocess: return "preprocess";
    case Stage::kClustering: return "clustering";
    case Stage::kSplitMerge: return "split_merge";
    case Stage::kOrthogonalFit: return "orthogonal_fit";
    case Stage::kMotionEstimate: return "motion_estimate";
    case Stage::kLineMap: return "line_map";
    case Stage::kStep: return "ortho_slam_step";
    case Stage::kCount: break;
  }
  return "?";
}

StageRunner::StageRunner()
    : heading_(scan_scratch_.scratch()), slam_(scan_scratch_.scratch().points) {
  reset();
}

void StageRunner::reset() {
  heading_.reset(0.0f);
  slam_.reset(slam::Pose2{0.0f, 0.0f, 0.0f});
  has_last_ = false;
  last_ms_ = 0;
}

}  // namespace icam::bench
