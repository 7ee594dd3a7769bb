#include "target/slam/preprocess.h"

#include <math.h>

namespace icam::slam {
namespace {
constexpr float kMetresPerMillimetre = 0.001f;
}

PreprocessStats preprocess(const Scan& scan, float yaw_rad, const SlamParams& params,
                           ScanPoints& out) {
  PreprocessStats stats;
  out.clear();
  uint16_t count = scan.range_mm == nullptr ? 0 : scan.count;
  const uint16_t capacity = static_cast<uint16_t>(out.capacity());
  if (count > capacity) {
    stats.truncated = true;
    stats.dropped_points = static_cast<uint16_t>(count - capacity);
    count = capacity;
  }
  for (uint16_t i = 0; i < count; ++i) {
    const float r_m = static_cast<float>(scan.range_mm[i]) * kMetresPerMillimetre;
    if (!scan_value_valid(scan, i) || r_m > params.max_range_used_m) {
      ++stats.dropped_points;
      continue;
    }
    // Body angle plus heading: the beam's direction in the world.
    const float a = yaw_rad + scan.angle_first_rad + static_cast<float>(i) * scan.angle_step_rad;
    (void)out.push_back(Point2{r_m * cosf(a), r_m * sinf(a)});  // cannot fail: count <= capacity
  }
  stats.valid_points = static_cast<uint16_t>(out.size());
  return stats;
}

}  // namespace icam::slam
