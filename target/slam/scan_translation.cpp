#include "target/slam/scan_translation.h"

#include <math.h>

namespace icam::slam {
namespace {
constexpr float kMetresPerMillimetre = 0.001f;
constexpr float kSecondsPerMillisecond = 0.001f;
constexpr uint32_t kBackwardsMs = 0x80000000u;
constexpr int16_t kBins = static_cast<int16_t>(kTranslationBins);
constexpr float kHalfSpanBins = 0.5f * static_cast<float>(kTranslationBins);

float distance_m(const Point2& a, const Point2& b) { return hypotf(a.x_m - b.x_m, a.y_m - b.y_m); }

// Adds weight at position_m (linear interpolation between bin centres); outside: dropped.
void add(float* bins, float bin_width_m, float position_m, float weight) {
  const float pos = position_m / bin_width_m + kHalfSpanBins - 0.5f;
  const float lower = floorf(pos);
  if (!(lower >= 0.0f) || lower + 1.0f >= static_cast<float>(kTranslationBins)) return;
  const int16_t b = static_cast<int16_t>(lower);
  const float frac = pos - lower;
  bins[b] += weight * (1.0f - frac);
  bins[b + 1] += weight * frac;
}
}  // namespace

ScanTranslationTracker::ScanTranslationTracker(PointScratch points, const ScanTranslationParams& params)
    : params_(params), points_(points) {}

void ScanTranslationTracker::reset() {
  has_previous_ = false;
  have_velocity_[0] = have_velocity_[1] = false;
}

void ScanTranslationTracker::fill(const Scan& scan, float yaw_rad) {
  points_.clear();
  const float max_range_m = params_.max_range_m;
  const float c = cosf(yaw_rad), s = sinf(yaw_rad);
  if (scan.range_mm != nullptr) {
    for (uint16_t i = 0; i < scan.count; ++i) {
      if (!scan_value_valid(scan, i)) continue;
      const float r_m = static_cast<float>(scan.range_mm[i]) * kMetresPerMillimetre;
      if (r_m > max_range_m) continue;
      const float a = scan.angle_first_rad + static_cast<float>(i) * scan.angle_step_rad;
      const float bx = r_m * cosf(a), by = r_m * sinf(a);
      // World orientation, centred on the vehicle. A full buffer drops the rest of the scan.
      if (!points_.push_back(Point2{c * bx - s * by, s * bx + c * by})) break;
    }
  }
  for (Histogram& h : now_) {
    for (float& b : h.bin) b = 0.0f;
    h.points = 0;
  }
  const uint16_t n = static_cast<uint16_t>(points_.size());
  const uint16_t k = params_.neighbour_points;
  const float sin_facing = sinf(params_.min_facing_rad);
  // Spacing of neighbouring beams on a surface seen at the grazing incidence, per metre of range.
  const float grazing_per_m = fabsf(scan.angle_step_rad) / sinf(params_.grazing_incidence_rad);
  auto same_surface = [&](uint16_t a, uint16_t b) {
    const Point2& pa = points_[a];
    const float range_m = hypotf(pa.x_m, pa.y_m);
    const float per_point_m = params_.neighbour_gap_m > grazing_per_m * range_m ? params_.neighbour_gap_m
                                                                                 : grazing_per_m * range_m;
    return distance_m(pa, points_[b]) <= per_point_m * static_cast<float>(k);
  };
  for (uint16_t i = 0; i < n; ++i) {
    const Point2& p = points_[i];
    // The chord between the neighbours k points away on each side that lie on the same
    // surface (the point itself on a side without one); none on either side: isolated.
    uint16_t lo = i >= k && same_surface(i, static_cast<uint16_t>(i - k)) ? static_cast<uint16_t>(i - k) : i;
    uint16_t hi = i + k < n && same_surface(i, static_cast<uint16_t>(i + k)) ? static_cast<uint16_t>(i + k) : i;
    if (lo == hi && params_.collinear_ratio > 0.0f && i >= k && i + k < n) {
      // Far-apart neighbours in line with the point: a wall at a grazing angle.
      const Point2& a = points_[i - k];
      const Point2& b = points_[i + k];
      const float len = distance_m(a, b);
      const float off_chord_m =
          len > 0.0f ? fabsf((b.x_m - a.x_m) * (p.y_m - a.y_m) - (b.y_m - a.y_m) * (p.x_m - a.x_m)) / len : 0.0f;
      if (len > 0.0f && off_chord_m <= params_.collinear_ratio * len) {
        lo = static_cast<uint16_t>(i - k);
        hi = static_cast<uint16_t>(i + k);
      }
    }
    bool faces_x = params_.count_isolated, faces_y = params_.count_isolated;
    if (lo != hi) {
      const Point2& a = points_[lo];
      const Point2& b = points_[hi];
      const float len = distance_m(a, b);
      faces_x = faces_y = false;
      if (len > 0.0f) {
        // A surface faces x when it runs across x: its direction's y share is large.
        faces_x = fabsf(b.y_m - a.y_m) / len >= sin_facing;
        faces_y = fabsf(b.x_m - a.x_m) / len >= sin_facing;
      }
    }
    if (faces_x) {
      add(now_[0].bin, params_.bin_width_m, p.x_m, 1.0f);
      ++now_[0].points;
    }
    if (faces_y) {
      add(now_[1].bin, params_.bin_width_m, p.y_m, 1.0f);
      ++now_[1].points;
    }
  }
}

float ScanTranslationTracker::correlation(const Histogram& now, const Histogram& before, int16_t shift) const {
  // The vehicle moved by d: a point at u before is at u - d now, so now[b] = before[b + d].
  float sum = 0.0f;
  const int16_t from = shift < 0 ? static_cast<int16_t>(-shift) : 0;
  const int16_t to = shift > 0 ? static_cast<int16_t>(kBins - shift) : kBins;
  for (int16_t b = from; b < to; ++b) sum += now.bin[b] * before.bin[b + shift];
  return sum;
}

AxisTranslation ScanTranslationTracker::correlate(const Histogram& now, const Histogram& before,
                                                  float reach_m) const {
  AxisTranslation out;
  out.points = now.points;
  if (now.points < params_.min_points || before.points < params_.min_points) return out;
  float energy_now = 0.0f, energy_before = 0.0f;
  for (int16_t b = 0; b < kBins; ++b) {
    energy_now += now.bin[b] * now.bin[b];
    energy_before += before.bin[b] * before.bin[b];
  }
  const float norm = sqrtf(energy_now * energy_before);
  if (!(norm > 0.0f)) return out;
  int16_t reach = static_cast<int16_t>(ceilf(reach_m / params_.bin_width_m));
  if (reach > kBins / 2) reach = kBins / 2;
  int16_t best = 0;
  float best_c = -1.0f;
  for (int16_t s = static_cast<int16_t>(-reach); s <= reach; ++s) {
    const float c = correlation(now, before, s);
    if (c > best_c || (c == best_c && (s < 0 ? -s : s) < (best < 0 ? -best : best))) {
      best_c = c;
      best = s;
    }
  }
  out.quality = best_c / norm;
  if (out.quality < params_.min_quality) return out;
  // A clear peak: the correlation a flank away on each side is well below it.
  const int16_t flank = static_cast<int16_t>(ceilf(params_.peak_flank_m / params_.bin_width_m));
  for (int16_t side = -1; side <= 1; side = static_cast<int16_t>(side + 2)) {
    int16_t s = static_cast<int16_t>(best + side * flank);
    if (s > reach) s = reach;
    if (s < -reach) s = static_cast<int16_t>(-reach);
    if (s == best) return out;  // the peak is at the edge of the search: not a measurement
    if (correlation(now, before, s) > params_.peak_ratio * best_c) return out;
  }
  const float left = correlation(now, before, static_cast<int16_t>(best - 1));
  const float right = correlation(now, before, static_cast<int16_t>(best + 1));
  const float curvature = left - 2.0f * best_c + right;
  float offset = curvature < 0.0f ? 0.5f * (left - right) / curvature : 0.0f;
  if (offset > 0.5f) offset = 0.5f;
  if (offset < -0.5f) offset = -0.5f;
  out.valid = true;
  out.move_m = (static_cast<float>(best) + offset) * params_.bin_width_m;
  return out;
}

ScanTranslation ScanTranslationTracker::measure(const Scan& scan, float yaw_rad, uint32_t now_ms) {
  ScanTranslation out;
  if (!isfinite(yaw_rad)) {
    has_previous_ = false;  // the scan cannot be placed: the next one has nothing to compare with
    have_velocity_[0] = have_velocity_[1] = false;
    return out;
  }
  fill(scan, yaw_rad);
  if (has_previous_) {
    const uint32_t diff_ms = static_cast<uint32_t>(now_ms - previous_ms_);
    const float dt_s = diff_ms < kBackwardsMs ? static_cast<float>(diff_ms) * kSecondsPerMillisecond : 0.0f;
    const float reach_m = params_.max_speed_mps * dt_s + params_.search_margin_m;
    out.x = correlate(now_[0], before_[0], reach_m);
    out.y = correlate(now_[1], before_[1], reach_m);
    AxisTranslation* axes[2] = {&out.x, &out.y};
    for (uint8_t a = 0; a < 2; ++a) {
      AxisTranslation& t = *axes[a];
      if (t.valid) {
        if (dt_s > 0.0f) {
          // Bounded by the search's speed: the margin over a short dt is no speed.
          const float v = t.move_m / dt_s, vmax = params_.max_speed_mps;
          velocity_mps_[a] = v > vmax ? vmax : (v < -vmax ? -vmax : v);
        }
        have_velocity_[a] = dt_s > 0.0f || have_velocity_[a];
        since_measured_s_[a] = 0.0f;
        continue;
      }
      since_measured_s_[a] += dt_s;
      if (have_velocity_[a] && since_measured_s_[a] <= params_.coast_s) {
        t.valid = true;
        t.coasted = true;
        t.move_m = velocity_mps_[a] * dt_s;
      }
    }
  }
  before_[0] = now_[0];
  before_[1] = now_[1];
  previous_ms_ = now_ms;
  has_previous_ = true;
  return out;
}

}  // namespace icam::slam
