#include "target/nav/wall_sensing.h"

#include <math.h>

#include "target/nav/quantile.h"

namespace icam::nav {

namespace {
constexpr float kMedian = 0.5f;
constexpr uint8_t kBinUnknown = 0;
constexpr uint8_t kBinWall = 1;      // a return inside the strip
constexpr uint8_t kBinSeenFree = 2;  // a ray crossed the strip here to a return beyond it

struct Rotated {
  float x;
  float y;
};
Rotated rotate(const ScanPoint& p, float c, float s) { return {c * p.x_m - s * p.y_m, s * p.x_m + c * p.y_m}; }
bool finite(const ScanPoint& p) { return isfinite(p.x_m) && isfinite(p.y_m); }
}  // namespace

WallSensor::WallSensor(const WallSensingParams& params) : params_(params) {}

bool WallSensor::in_sector(Sector s, float x, float y) const {
  switch (s) {
    case Sector::kLeft:
      return fabsf(x) <= params_.side_half_length_m && y > params_.min_range_m && y <= params_.side_max_m;
    case Sector::kRight:
      return fabsf(x) <= params_.side_half_length_m && -y > params_.min_range_m && -y <= params_.side_max_m;
    case Sector::kFront:
      return fabsf(y) <= params_.front_half_width_m && x > params_.min_range_m && x <= params_.front_max_m;
  }
  return false;
}

size_t WallSensor::gather(Sector s, const ScanPoint* points, size_t count, float c, float sn) {
  // Two passes: count, then keep every stride-th point, so a dense sector is thinned evenly
  // along the scan instead of keeping only its first part.
  size_t in = 0;
  for (size_t i = 0; i < count; ++i) {
    if (!finite(points[i])) continue;
    const Rotated r = rotate(points[i], c, sn);
    if (in_sector(s, r.x, r.y)) ++in;
  }
  const size_t stride = in > kSectorCapacity ? (in + kSectorCapacity - 1) / kSectorCapacity : 1;
  if (stride > 1) ++thinned_sectors_;
  size_t seen = 0;
  size_t kept = 0;
  for (size_t i = 0; i < count && kept < kSectorCapacity; ++i) {
    if (!finite(points[i])) continue;
    const Rotated r = rotate(points[i], c, sn);
    if (!in_sector(s, r.x, r.y)) continue;
    if (seen++ % stride != 0) continue;
    scratch_[kept++] = s == Sector::kLeft ? r.y : (s == Sector::kRight ? -r.y : r.x);
  }
  return kept;
}

void WallSensor::find_opening(const ScanPoint* points, size_t count, float c, float sn, WallReport* out) {
  const float span = params_.opening_to_m - params_.opening_from_m;
  if (!(span > 0.0f) || !(params_.opening_bin_m > 0.0f)) return;
  size_t n_bins = static_cast<size_t>(ceilf(span / params_.opening_bin_m));
  if (n_bins > kMaxOpeningBins) n_bins = kMaxOpeningBins;  // a wider bin then: still covers span
  if (n_bins == 0) return;
  const float bin = span / static_cast<float>(n_bins);
  for (size_t b = 0; b < n_bins; ++b) bins_[b] = kBinUnknown;
  for (size_t i = 0; i < count; ++i) {
    if (!finite(points[i])) continue;
    const Rotated r = rotate(points[i], c, sn);
    if (r.y <= params_.min_range_m) continue;
    // A return beyond the strip: its ray crossed the strip's outer edge at x·depth/y.
    const bool beyond = r.y > params_.opening_depth_m;
    const float x = beyond ? r.x * params_.opening_depth_m / r.y : r.x;
    if (x < params_.opening_from_m || x >= params_.opening_to_m) continue;
    size_t b = static_cast<size_t>((x - params_.opening_from_m) / bin);
    if (b >= n_bins) b = n_bins - 1;
    bins_[b] = static_cast<uint8_t>(bins_[b] | (beyond ? kBinSeenFree : kBinWall));
  }
  // The first free run (from behind to ahead) long enough and seen free enough is the opening
  // to turn into.
  size_t run_start = 0;
  size_t run = 0;
  size_t seen_free = 0;
  for (size_t b = 0; b <= n_bins; ++b) {
    const bool wall = b == n_bins || (bins_[b] & kBinWall) != 0;
    if (!wall) {
      if (run == 0) {
        run_start = b;
        seen_free = 0;
      }
      ++run;
      if ((bins_[b] & kBinSeenFree) != 0) ++seen_free;
      continue;
    }
    const float length = static_cast<float>(run) * bin;
    const float free_fraction = run > 0 ? static_cast<float>(seen_free) / static_cast<float>(run) : 0.0f;
    if (run > 0 && length >= params_.opening_min_width_m && free_fraction >= params_.opening_min_seen_free) {
      const float edge_x = params_.opening_from_m + static_cast<float>(run_start) * bin;
      if (run_start > 0 && wall_continues(points, count, c, sn, edge_x)) {
        ++receding_walls_;  // the wall recedes smoothly past the depth: look further ahead
      } else {
        out->opening_left = true;
        out->opening_start_m = edge_x;
        out->opening_length_m = length;
        return;
      }
    }
    run = 0;
  }
}

bool WallSensor::wall_continues(const ScanPoint* points, size_t count, float c, float sn, float edge_x_m) const {
  // The line of the wall before the edge: the principal axis of its strip returns (a total
  // least-squares fit: the wall may run at any angle). Sums about a reference point, the
  // edge, keep the float sums well conditioned.
  const float fit_from = edge_x_m - params_.opening_edge_fit_m;
  float sx = 0.0f, sy = 0.0f, sxx = 0.0f, syy = 0.0f, sxy = 0.0f;
  uint32_t n = 0;
  for (size_t i = 0; i < count; ++i) {
    if (!finite(points[i])) continue;
    const Rotated r = rotate(points[i], c, sn);
    if (r.y <= params_.min_range_m || r.y > params_.opening_depth_m) continue;
    if (r.x < fit_from || r.x >= edge_x_m) continue;
    const float dx = r.x - edge_x_m;
    sx += dx;
    sy += r.y;
    sxx += dx * dx;
    syy += r.y * r.y;
    sxy += dx * r.y;
    ++n;
  }
  if (n < params_.opening_edge_min_points) return false;
  const float inv_n = 1.0f / static_cast<float>(n);
  const float mx = sx * inv_n;
  const float my = sy * inv_n;
  const float cxx = sxx * inv_n - mx * mx;
  const float cyy = syy * inv_n - my * my;
  const float cxy = sxy * inv_n - mx * my;
  const float angle = 0.5f * atan2f(2.0f * cxy, cxx - cyy);
  const float ux = cosf(angle);
  const float uy = sinf(angle);
  // The returns beyond the depth whose rays cross the stretch's first part.
  const float check_to = edge_x_m + params_.opening_check_m;
  uint32_t tested = 0;
  uint32_t on_line = 0;
  for (size_t i = 0; i < count; ++i) {
    if (!finite(points[i])) continue;
    const Rotated r = rotate(points[i], c, sn);
    if (r.y <= params_.opening_depth_m) continue;
    const float x_cross = r.x * params_.opening_depth_m / r.y;
    if (x_cross < edge_x_m || x_cross >= check_to) continue;
    ++tested;
    const float off = (r.x - edge_x_m - mx) * uy - (r.y - my) * ux;
    if (fabsf(off) <= params_.opening_continuation_tol_m) ++on_line;
  }
  if (tested == 0) return false;  // nothing seen past the edge: no evidence either way
  return static_cast<float>(on_line) > params_.opening_max_continuation * static_cast<float>(tested);
}

float WallSensor::side_distance(size_t n) {
  const float reference = quantile_in_place(scratch_, n, params_.side_reference_quantile);
  // Compact the values within the band beyond the reference (and all nearer ones) in place.
  size_t kept = 0;
  for (size_t i = 0; i < n; ++i) {
    if (scratch_[i] <= reference + params_.side_band_m) scratch_[kept++] = scratch_[i];
  }
  return quantile_in_place(scratch_, kept, kMedian);
}

WallReport WallSensor::sense(const ScanPoint* points, size_t count, float rotate_rad) {
  WallReport out;
  if (points == nullptr) return out;
  for (size_t i = 0; i < count; ++i) {
    if (!finite(points[i])) ++rejected_points_;
  }
  const float c = cosf(rotate_rad);
  const float sn = sinf(rotate_rad);

  size_t n = gather(Sector::kLeft, points, count, c, sn);
  if (n >= params_.min_side_points) {
    out.left_valid = true;
    out.left_m = side_distance(n);
  }
  n = gather(Sector::kRight, points, count, c, sn);
  if (n >= params_.min_side_points) {
    out.right_valid = true;
    out.right_m = side_distance(n);
  }
  n = gather(Sector::kFront, points, count, c, sn);
  if (n >= params_.min_front_points) {
    out.front_valid = true;
    out.front_m = quantile_in_place(scratch_, n, params_.front_quantile);
  }
  find_opening(points, count, c, sn, &out);
  return out;
}

}  // namespace icam::nav
