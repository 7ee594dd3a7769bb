#include "target/slam/orthogonal_fit.h"

#include <math.h>

#include "target/slam/angles.h"

namespace icam::slam {

OrthoFitStats orthogonal_fit(const ScanPoints& points, const ScanLines& lines,
                             const SlamParams& params, OrthoLines& out, float sensor_reach_m,
                             float beam_step_rad) {
  OrthoFitStats stats;
  out.clear();
  for (uint16_t k = 0; k < lines.size(); ++k) {
    const FittedLine& line = lines[k];
    const uint16_t n = line.points.size();
    if (n < params.line_min_points || line.length_m() < params.line_min_length_m) {
      ++stats.too_small;
      continue;
    }
    // The beam width bounds how well a line's offset is known: a value stands for a beam of
    // beam_step_rad (with MD's cluster, the smallest range of the group), so each point may
    // sit anywhere across that width, which moves it across the wall by up to range x width x
    // cos(incidence). Seen head-on (the end of a corridor 20 m away) that is nothing; seen
    // obliquely far away (a side wall 10 m ahead) it is decimetres, always to the same side,
    // and such a line would map the wall where it is not.
    const float centroid_range_m = sqrtf(line.cx_m * line.cx_m + line.cy_m * line.cy_m);
    // A line almost along the beams is no wall seen: its points lie at different ranges on
    // nearly one bearing (a wall seen edge-on, or depth steps past an edge lined up by the
    // beam width), and where they fall is a matter of which beam of a group hit what.
    if (centroid_range_m > 0.0f) {
      const float cos_incidence = fabsf(line.ux * line.cx_m + line.uy * line.cy_m) / centroid_range_m;
      const float sin_incidence = fabsf(line.ux * line.cy_m - line.uy * line.cx_m) / centroid_range_m;
      if (centroid_range_m * beam_step_rad * cos_incidence > params.max_beam_offset_error_m ||
          sin_incidence < sinf(params.min_incidence_rad)) {
        ++stats.beam_limited;
        continue;
      }
    }
    const float tol = orthogonal_tolerance_rad(params, n);
    const float angle = atan2f(line.uy, line.ux);
    // Distance of the direction (modulo 180 deg) from the x axis and from the y axis.
    const float off_x = fabsf(wrap_symmetric(angle, kPi));
    const float off_y = fabsf(wrap_symmetric(angle - kHalfPi, kPi));
    OrthoLine o;
    if (off_x <= tol && off_x <= off_y) {
      o.axis = Axis::kX;
    } else if (off_y <= tol) {
      o.axis = Axis::kY;
    } else {
      ++stats.off_axis;
      continue;
    }
    // Across: the points' mean (the least-squares offset of an axis-parallel line).
    // Along: the points' extent.
    float across = 0.0f;
    float lo = INFINITY, hi = -INFINITY;
    for (uint16_t i = line.points.begin; i < line.points.end; ++i) {
      const float a = o.axis == Axis::kX ? points[i].y_m : points[i].x_m;
      const float t = o.axis == Axis::kX ? points[i].x_m : points[i].y_m;
      across += a;
      if (t < lo) lo = t;
      if (t > hi) hi = t;
    }
    o.offset_m = across / static_cast<float>(n);
    o.from_m = lo;
    o.to_m = hi;
    o.points = n;
    // Real wall ends, from scan order (first/last point) to along order (from/to).
    const ScanLineEnds ends = wall_ends(points, lines, k, params, sensor_reach_m);
    const Point2& first = points[line.points.begin];
    const float t_first = o.axis == Axis::kX ? first.x_m : first.y_m;
    const bool first_is_from = (t_first - lo) <= (hi - t_first);
    const bool from_end = first_is_from ? ends.first_is_wall_end : ends.last_is_wall_end;
    const bool to_end = first_is_from ? ends.last_is_wall_end : ends.first_is_wall_end;
    o.wall_ends = static_cast<uint8_t>((from_end ? kFromIsWallEnd : 0) | (to_end ? kToIsWallEnd : 0));
    if (!out.push_back(o)) break;  // cannot happen: out has the capacity of lines
    ++stats.kept;
  }
  return stats;
}

}  // namespace icam::slam
