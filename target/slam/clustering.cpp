#include "target/slam/clustering.h"

#include <math.h>

namespace icam::slam {
namespace {
// Consecutive points count as neighbouring beams up to this many beam steps apart (the
// rounding of the bearings, a single lost beam).
constexpr float kNeighbourBeams = 2.5f;
}  // namespace

float cluster_gap_between_m(const Point2& a, const Point2& b, const SlamParams& params,
                            float beam_step_rad) {
  const float lambda = params.breakpoint_incidence_rad;
  if (!(lambda > 0.0f) || !(beam_step_rad > 0.0f) || beam_step_rad >= lambda) return params.cluster_gap_m;
  // Only for neighbouring beams: beams lost in between (no return) leave a gap whose width
  // says nothing about the surface.
  const float dphi = fabsf(atan2f(a.x_m * b.y_m - a.y_m * b.x_m, a.x_m * b.x_m + a.y_m * b.y_m));
  if (dphi > kNeighbourBeams * beam_step_rad) return params.cluster_gap_m;
  // The adaptive breakpoint (Borges and Aldon 2004): the farthest the next beam lands from
  // this point on a surface seen at incidence lambda. Far walls are sampled sparsely, so a
  // fixed q would cut the end wall of a corridor 20 m away into single points.
  const float range_a = sqrtf(a.x_m * a.x_m + a.y_m * a.y_m);
  const float adaptive = range_a * sinf(beam_step_rad) / sinf(lambda - beam_step_rad);
  return adaptive > params.cluster_gap_m ? adaptive : params.cluster_gap_m;
}

bool same_cluster(const Point2& a, const Point2& b, const SlamParams& params, float beam_step_rad) {
  const float dx = b.x_m - a.x_m;
  const float dy = b.y_m - a.y_m;
  const float gap = cluster_gap_between_m(a, b, params, beam_step_rad);
  return dx * dx + dy * dy <= gap * gap;
}

ClusterStats cluster_points(const ScanPoints& points, const SlamParams& params, Clusters& out,
                           float beam_step_rad) {
  ClusterStats stats;
  out.clear();
  const uint16_t n = static_cast<uint16_t>(points.size());
  uint16_t begin = 0;
  for (uint16_t i = 1; i <= n; ++i) {
    const bool split = i == n || !same_cluster(points[i - 1], points[i], params, beam_step_rad);
    if (!split) continue;
    const IndexRange r{begin, i};
    begin = i;
    if (r.size() < params.cluster_min_points || r.size() == 0) {
      ++stats.small_dropped;
      continue;
    }
    if (!out.push_back(r)) {
      stats.full = true;
      break;
    }
  }
  stats.clusters = static_cast<uint16_t>(out.size());
  return stats;
}

}  // namespace icam::slam
