#include "target/slam/see_through.h"

#include <math.h>

namespace icam::slam {

uint16_t remove_seen_through(LineMap& map, const ScanPoints& points, float x_m, float y_m,
                             const SlamParams& params) {
  const float margin_m = params.see_through_margin_m;
  uint16_t removed = 0;
  for (uint16_t i = map.size(); i-- > 0;) {
    const MapLine& line = map[i];
    // An x line lies at y = offset and runs along x; a y line the other way round.
    const bool x_line = line.axis == Axis::kX;
    const float across_m = line.offset_m - (x_line ? y_m : x_m);  // vehicle → line, signed
    const float along0_m = x_line ? x_m : y_m;
    if (fabsf(across_m) <= margin_m) continue;
    uint16_t through = 0;
    uint16_t on = 0;
    for (const Point2& q : points) {
      const float q_across_m = x_line ? q.y_m : q.x_m;
      const float q_along_m = x_line ? q.x_m : q.y_m;
      if (q_across_m * across_m <= 0.0f) continue;  // the ray goes away from the line
      // Where the ray (or its extension) meets the line's offset, along the line.
      const float along_m = along0_m + q_along_m * (across_m / q_across_m);
      if (along_m < line.from_m || along_m > line.to_m) continue;
      const float beyond_m = fabsf(q_across_m) - fabsf(across_m);
      if (beyond_m > margin_m) {
        ++through;
      } else if (beyond_m >= -margin_m) {
        ++on;
      }
    }
    if (through >= params.see_through_min_rays && through > on) {
      map.remove(i);
      ++removed;
    }
  }
  return removed;
}

}  // namespace icam::slam
