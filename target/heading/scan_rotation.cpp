#include "target/heading/scan_rotation.h"

#include <math.h>

#include "target/slam/angles.h"

namespace icam::heading {

using icam::slam::kPi;
using icam::slam::wrap_positive;

namespace {
constexpr float kBinWidthRad = kPi / static_cast<float>(kRotationBins);
constexpr int16_t kBins = static_cast<int16_t>(kRotationBins);

int16_t distance(int16_t a, int16_t b) { return static_cast<int16_t>(a > b ? a - b : b - a); }

int16_t wrap_bin(int32_t b) {
  b %= kBins;
  return static_cast<int16_t>(b < 0 ? b + kBins : b);
}
}  // namespace

void ScanRotationTracker::clear() {
  has_previous_ = false;
  previous_weight_ = 0.0f;
  begin_scan();
}

void ScanRotationTracker::begin_scan() {
  for (float& w : current_) w = 0.0f;
  current_weight_ = 0.0f;
}

void ScanRotationTracker::add(float angle_rad, float weight) {
  if (!(weight > 0.0f) || !isfinite(angle_rad)) return;
  // Linear interpolation between the two nearest bin centres keeps sub-bin information
  // for the parabolic refinement.
  const float pos = wrap_positive(angle_rad, kPi) / kBinWidthRad - 0.5f;
  const float lower = floorf(pos);
  const float frac = pos - lower;
  const int16_t b = wrap_bin(static_cast<int32_t>(lower));
  current_[b] += weight * (1.0f - frac);
  current_[wrap_bin(b + 1)] += weight * frac;
  current_weight_ += weight;
}

float ScanRotationTracker::correlation(int16_t shift) const {
  // A turn by delta moves every direction in the scanner's frame by -delta: now[b] is
  // previous[b + delta / bin width].
  float sum = 0.0f;
  for (int16_t b = 0; b < kBins; ++b) sum += current_[b] * previous_[wrap_bin(b + shift)];
  return sum;
}

ScanRotation ScanRotationTracker::measure(float predicted_rotation_rad, const HeadingParams& p) {
  ScanRotation out;
  const bool comparable = has_previous_ && previous_weight_ >= p.rotation_min_weight &&
                          current_weight_ >= p.rotation_min_weight && isfinite(predicted_rotation_rad);
  if (comparable) {
    float energy_now = 0.0f, energy_previous = 0.0f;
    for (int16_t b = 0; b < kBins; ++b) {
      energy_now += current_[b] * current_[b];
      energy_previous += previous_[b] * previous_[b];
    }
    const float norm = sqrtf(energy_now * energy_previous);
    const int16_t centre = static_cast<int16_t>(lroundf(predicted_rotation_rad / kBinWidthRad) % kBins);
    int16_t reach = static_cast<int16_t>(p.rotation_search_rad / kBinWidthRad);
    // The histogram's period is 180 degrees: a wider search would meet its own start again.
    if (reach > kBins / 2 - 1) reach = kBins / 2 - 1;
    int16_t best = centre;
    float best_c = -1.0f;
    for (int16_t s = static_cast<int16_t>(centre - reach); s <= centre + reach; ++s) {
      const float c = correlation(s);
      const bool nearer = distance(s, centre) < distance(best, centre);
      if (c > best_c || (c == best_c && nearer)) {
        best_c = c;
        best = s;
      }
    }
    out.quality = norm > 0.0f ? best_c / norm : 0.0f;
    if (out.quality >= p.rotation_min_quality) {
      const float left = correlation(static_cast<int16_t>(best - 1));
      const float right = correlation(static_cast<int16_t>(best + 1));
      const float curvature = left - 2.0f * best_c + right;
      // The vertex of the parabola through the three shifts (within half a bin of the best).
      float offset = curvature < 0.0f ? 0.5f * (left - right) / curvature : 0.0f;
      if (offset > 0.5f) offset = 0.5f;
      if (offset < -0.5f) offset = -0.5f;
      out.valid = true;
      out.rotation_rad = (static_cast<float>(best) + offset) * kBinWidthRad;
    }
  }
  for (int16_t b = 0; b < kBins; ++b) previous_[b] = current_[b];
  previous_weight_ = current_weight_;
  has_previous_ = true;
  return out;
}

}  // namespace icam::heading
