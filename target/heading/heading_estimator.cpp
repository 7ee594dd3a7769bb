#include "target/heading/heading_estimator.h"

#include <math.h>

#include "target/heading/surface_direction.h"
#include "target/heading/wall_runs.h"
#include "target/slam/angles.h"

namespace icam::heading {

using icam::slam::kHalfPi;
using icam::slam::wrap_positive;
using icam::slam::wrap_symmetric;

namespace {
constexpr float kMetresPerMillimetre = 0.001f;
}

HeadingEstimator::HeadingEstimator(HeadingScratch scratch, const HeadingParams& params)
    : params_(params),
      // Without a directions buffer no point can be kept.
      points_(scratch.directions != nullptr ? scratch.points : icam::slam::PointScratch{}),
      directions_(scratch.directions) {
  histogram_.configure(params_.bin_width_rad);
}

void HeadingEstimator::reset(float initial_yaw_rad) {
  yaw_rad_ = initial_yaw_rad;
  histogram_.clear();
  rotation_.clear();
}

HeadingResult HeadingEstimator::update(const icam::slam::Scan& scan, float predicted_yaw_rad) {
  const float previous_yaw_rad = yaw_rad_;
  if (isfinite(predicted_yaw_rad)) yaw_rad_ = predicted_yaw_rad;
  HeadingResult result;

  // Body-frame points of the valid values, in beam order.
  points_.clear();
  uint16_t count = scan.count;
  const uint16_t capacity = static_cast<uint16_t>(points_.capacity());
  if (count > capacity) {
    count = capacity;
    result.scan_truncated = true;
  }
  if (scan.range_mm == nullptr) count = 0;
  for (uint16_t i = 0; i < count; ++i) {
    if (!icam::slam::scan_value_valid(scan, i)) continue;
    const float r_m = static_cast<float>(scan.range_mm[i]) * kMetresPerMillimetre;
    const float a = scan.angle_first_rad + static_cast<float>(i) * scan.angle_step_rad;
    // Cannot fail: count <= capacity.
    (void)points_.push_back(icam::slam::Point2{r_m * cosf(a), r_m * sinf(a)});
  }
  result.valid_points = static_cast<uint16_t>(points_.size());

  // A wall at direction alpha in the body frame lies at alpha + yaw in the world, where
  // walls point at multiples of 90 degrees: each direction votes for yaw = -alpha (mod 90).
  histogram_.clear();
  rotation_.begin_scan();
  const uint16_t n = static_cast<uint16_t>(points_.size());
  for (uint16_t i = 0; i < n; ++i) {
    const SurfaceDirection d = local_surface_direction(points_.data(), n, i, params_);
    directions_[i] = d.valid ? quantise_direction(d.angle_rad) : kNoDirection;
    if (!d.valid) continue;
    histogram_.add(-d.angle_rad, d.weight);
    if (params_.track_rotation) rotation_.add(d.angle_rad, d.weight);
    ++result.directions;
  }

  // The turn since the previous scan, searched around the predicted one, refines the
  // prediction (any surface correlates, so it also holds where no wall is measured below).
  if (params_.track_rotation) {
    const ScanRotation turn = rotation_.measure(yaw_rad_ - previous_yaw_rad, params_);
    result.rotation_valid = turn.valid;
    result.rotation_quality = turn.quality;
    if (turn.valid) {
      result.rotation_rad = turn.rotation_rad;
      yaw_rad_ = previous_yaw_rad + turn.rotation_rad;
    }
  }
  result.yaw_rad = yaw_rad_;

  // The peak near the prediction first, then anywhere within reach.
  const float previous_folded = wrap_positive(yaw_rad_, kHalfPi);
  const float total = histogram_.total_weight();
  auto acceptable = [&](const HistogramPeak& p) {
    return p.found && p.support >= params_.min_support && total > 0.0f &&
           p.support / total >= params_.min_quality;
  };
  HistogramPeak peak = histogram_.find_peak(previous_folded, params_.track_window_rad,
                                            params_.smooth_half_width_rad,
                                            params_.refine_half_width_rad, params_.refine_iterations);
  if (!acceptable(peak) && params_.max_yaw_change_rad > params_.track_window_rad) {
    peak = histogram_.find_peak(previous_folded, params_.max_yaw_change_rad,
                                params_.smooth_half_width_rad, params_.refine_half_width_rad,
                                params_.refine_iterations);
  }
  if (!peak.found) return result;
  result.support = peak.support;
  result.quality = total > 0.0f ? peak.support / total : 0.0f;
  if (!acceptable(peak)) return result;

  // Below the bin width: least-squares lines over the walls agreeing with the peak.
  float folded = peak.angle_rad;
  const RunRefinement runs =
      refine_over_runs(points_.data(), directions_, n, peak.angle_rad, params_);
  if (runs.valid) folded = runs.yaw_folded_rad;
  result.wall_runs = runs.runs;

  // The solution nearest the previous heading among yaw = folded + k * 90 deg.
  yaw_rad_ += wrap_symmetric(folded - previous_folded, kHalfPi);
  result.valid = true;
  result.yaw_rad = yaw_rad_;
  return result;
}

}  // namespace icam::heading
