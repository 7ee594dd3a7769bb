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
constexpr float kSecondsPerMillisecond = 0.001f;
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
  have_measured_stamp_ = false;
  far_scans_ = 0;
  slanted_count_ = 0;  // learned against the old frame's axes
  rotation_.clear();
}

void HeadingEstimator::learn_slanted(float axes_folded_rad, float total_weight) {
  // The strongest peak at least min_offset_rad from the axes on either side: search around
  // the point opposite them in the folded circle. Nearer, the peak's two readings (as the
  // wall and as an axis) would both fall in the prediction's windows.
  const float min_offset_rad = params_.track_window_rad + params_.slanted_track_window_rad;
  const float reach_rad = 0.5f * kHalfPi - min_offset_rad;
  const HistogramPeak second =
      histogram_.find_peak(wrap_positive(axes_folded_rad + 0.5f * kHalfPi, kHalfPi), reach_rad,
                           params_.smooth_half_width_rad, params_.refine_half_width_rad,
                           params_.refine_iterations);
  if (!second.found || second.support < params_.min_support ||
      second.support < params_.slanted_min_quality * total_weight) {
    return;
  }
  const uint16_t n = static_cast<uint16_t>(points_.size());
  const RunRefinement runs = refine_over_runs(points_.data(), directions_, n, second.angle_rad, params_);
  const float angle_rad = runs.valid ? runs.yaw_folded_rad : second.angle_rad;
  const float offset_rad = wrap_positive(angle_rad - axes_folded_rad, kHalfPi);
  // The refinement may have walked back towards the axes.
  if (offset_rad < min_offset_rad || offset_rad > kHalfPi - min_offset_rad) return;
  for (uint8_t i = 0; i < slanted_count_; ++i) {
    SlantedDirection& d = slanted_[i];
    if (fabsf(offset_rad - d.offset_rad) > params_.slanted_agreement_rad) continue;
    // Offsets stay clear of 0 and 90 deg, so the plain weighted mean does not wrap.
    d.offset_rad = (d.offset_rad * d.weight + offset_rad * second.support) / (d.weight + second.support);
    d.weight += second.support;
    if (d.sightings < UINT16_MAX) ++d.sightings;
    return;
  }
  uint8_t slot = slanted_count_;
  if (slanted_count_ < kMaxSlantedDirections) {
    ++slanted_count_;
  } else {
    slot = 0;  // full: the least seen gives way
    for (uint8_t i = 1; i < slanted_count_; ++i) {
      if (slanted_[i].sightings < slanted_[slot].sightings) slot = i;
    }
  }
  slanted_[slot] = SlantedDirection{offset_rad, second.support, 1};
}

bool HeadingEstimator::measure_from_slanted(float previous_folded_rad, float total_weight,
                                            float& axes_folded_rad, HistogramPeak& used) {
  bool found = false;
  for (uint8_t i = 0; i < slanted_count_; ++i) {
    const SlantedDirection& d = slanted_[i];
    if (d.sightings < params_.slanted_min_sightings) continue;
    const float expected_rad = wrap_positive(previous_folded_rad + d.offset_rad, kHalfPi);
    const HistogramPeak p = histogram_.find_peak(expected_rad, params_.slanted_track_window_rad,
                                                 params_.smooth_half_width_rad,
                                                 params_.refine_half_width_rad, params_.refine_iterations);
    if (!p.found || p.support < params_.min_support || p.support < params_.min_quality * total_weight) continue;
    if (fabsf(wrap_symmetric(p.angle_rad - expected_rad, kHalfPi)) > params_.slanted_track_window_rad) continue;
    if (found && p.support <= used.support) continue;
    const uint16_t n = static_cast<uint16_t>(points_.size());
    const RunRefinement runs = refine_over_runs(points_.data(), directions_, n, p.angle_rad, params_);
    const float angle_rad = runs.valid ? runs.yaw_folded_rad : p.angle_rad;
    axes_folded_rad = wrap_positive(angle_rad - d.offset_rad, kHalfPi);
    used = p;
    found = true;
  }
  return found;
}

bool HeadingEstimator::far_peak_allowed(const HistogramPeak& peak, float previous_folded_rad,
                                        float reach_rad, HeadingResult& result) {
  const float offset_rad = wrap_symmetric(peak.angle_rad - previous_folded_rad, kHalfPi);
  if (fabsf(offset_rad) <= params_.track_window_rad) {
    far_scans_ = 0;  // the wider search found a peak near the prediction after all
    return true;
  }
  // The refinement re-centres on the weighted mean and can walk out of the window it was
  // searched in (from a flank at the window's edge onto a slanted wall's peak beyond it).
  if (fabsf(offset_rad) > reach_rad) {
    far_scans_ = 0;
    return false;
  }
  // A world-fixed wall keeps its offset from a prediction that follows the turn.
  const bool agrees = far_scans_ > 0 && fabsf(offset_rad - far_offset_rad_) <= params_.far_peak_agreement_rad;
  far_scans_ = agrees ? static_cast<uint8_t>(far_scans_ < UINT8_MAX ? far_scans_ + 1 : far_scans_) : 1;
  far_offset_rad_ = offset_rad;
  if (far_scans_ >= params_.far_peak_confirm_scans) return true;
  result.far_peak_held = true;
  result.far_peak_scans = far_scans_;
  return false;
}

HeadingResult HeadingEstimator::update(const icam::slam::Scan& scan, float predicted_yaw_rad,
                                       PredictionSource source) {
  const float previous_yaw_rad = yaw_rad_;
  if (isfinite(predicted_yaw_rad)) yaw_rad_ = predicted_yaw_rad;
  HeadingResult result;
  if (!have_measured_stamp_) {
    measured_stamp_ms_ = scan.stamp_ms;
    have_measured_stamp_ = true;
  }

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
  const bool motion = source == PredictionSource::kVehicleMotion;
  float wide_rad = params_.max_yaw_change_rad;
  if (motion) {
    // As far as the prediction can have drifted since the last measurement.
    const float since_s = static_cast<float>(scan.stamp_ms - measured_stamp_ms_) * kSecondsPerMillisecond;
    const float drift_rad = params_.track_window_rad + params_.motion_drift_rate_rps * since_s;
    if (drift_rad < wide_rad) wide_rad = drift_rad;
  }
  // With a motion prediction "near" is where the refined peak ends, not where it was found.
  const bool near = acceptable(peak) &&
                    (!motion || fabsf(wrap_symmetric(peak.angle_rad - previous_folded, kHalfPi)) <=
                                    params_.track_window_rad);
  if (near) far_scans_ = 0;
  if (!near && params_.learn_slanted_walls && slanted_count_ > 0) {
    // No axis near the prediction: a slanted wall already measured against the axes, where
    // the prediction puts it, is a better measurement than a far peak or none.
    float axes_folded_rad = 0.0f;
    HistogramPeak used;
    if (measure_from_slanted(previous_folded, total, axes_folded_rad, used)) {
      far_scans_ = 0;
      result.support = used.support;
      result.quality = total > 0.0f ? used.support / total : 0.0f;
      result.from_slanted_wall = true;
      yaw_rad_ += wrap_symmetric(axes_folded_rad - previous_folded, kHalfPi);
      result.valid = true;
      result.yaw_rad = yaw_rad_;
      measured_stamp_ms_ = scan.stamp_ms;
      return result;
    }
  }
  if (!near && wide_rad > params_.track_window_rad) {
    peak = histogram_.find_peak(previous_folded, wide_rad, params_.smooth_half_width_rad,
                                params_.refine_half_width_rad, params_.refine_iterations);
  }
  if (!peak.found || !acceptable(peak)) far_scans_ = 0;  // no far candidate on this scan
  if (!peak.found) return result;
  result.support = peak.support;
  result.quality = total > 0.0f ? peak.support / total : 0.0f;
  if (!acceptable(peak)) return result;
  if (motion && !near && !far_peak_allowed(peak, previous_folded, wide_rad, result)) return result;

  // Below the bin width: least-squares lines over the walls agreeing with the peak.
  float folded = peak.angle_rad;
  const RunRefinement runs =
      refine_over_runs(points_.data(), directions_, n, peak.angle_rad, params_);
  if (runs.valid) folded = runs.yaw_folded_rad;
  result.wall_runs = runs.runs;

  if (params_.learn_slanted_walls) learn_slanted(folded, total);

  // The solution nearest the previous heading among yaw = folded + k * 90 deg.
  yaw_rad_ += wrap_symmetric(folded - previous_folded, kHalfPi);
  result.valid = true;
  result.yaw_rad = yaw_rad_;
  measured_stamp_ms_ = scan.stamp_ms;
  return result;
}

}  // namespace icam::heading
