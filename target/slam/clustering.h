// Step 3: the valid points split into clusters where consecutive points are more than
// q = cluster_gap_m apart. Each cluster is one coherent piece of the environment, and the
// line extraction never joins points across a cluster border.
#pragma once
#include <stdint.h>

#include "protocol/common/fixed_vector.h"
#include "target/slam/preprocess.h"
#include "target/slam/slam_params.h"

namespace icam::slam {

// Points [begin, end) of a ScanPoints buffer.
struct IndexRange {
  uint16_t begin = 0;
  uint16_t end = 0;
  uint16_t size() const { return static_cast<uint16_t>(end - begin); }
};

using Clusters = icam::FixedVector<IndexRange, kMaxClusters>;

struct ClusterStats {
  uint16_t clusters = 0;        // kept
  uint16_t small_dropped = 0;   // clusters below cluster_min_points
  bool full = false;            // more clusters than kMaxClusters: the rest were dropped
};

// The largest distance between consecutive points a, b of one cluster: cluster_gap_m, or
// more for far points of neighbouring beams (breakpoint_incidence_rad; beam_step_rad is
// the angle between values, Scan::angle_step_rad; 0: cluster_gap_m only).
float cluster_gap_between_m(const Point2& a, const Point2& b, const SlamParams& params,
                            float beam_step_rad = 0.0f);
bool same_cluster(const Point2& a, const Point2& b, const SlamParams& params, float beam_step_rad = 0.0f);

ClusterStats cluster_points(const ScanPoints& points, const SlamParams& params, Clusters& out,
                           float beam_step_rad = 0.0f);

}  // namespace icam::slam
