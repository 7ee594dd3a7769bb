#include "target/slam/wall_ends.h"

#include <math.h>

#include "target/slam/angles.h"
#include "target/slam/clustering.h"

namespace icam::slam {
namespace {

float range_m(const Point2& p) { return sqrtf(p.x_m * p.x_m + p.y_m * p.y_m); }

// Angle between two undirected lines, 0 .. pi/2.
float angle_between_rad(const FittedLine& a, const FittedLine& b) {
  float c = fabsf(a.ux * b.ux + a.uy * b.uy);
  if (c > 1.0f) c = 1.0f;
  return acosf(c);
}

bool is_wall_end(const ScanPoints& points, const ScanLines& lines, uint16_t k, bool at_first,
                 const SlamParams& params, float reach_m) {
  const FittedLine& line = lines[k];
  const uint16_t e = at_first ? line.points.begin : static_cast<uint16_t>(line.points.end - 1);
  const int32_t n = at_first ? static_cast<int32_t>(e) - 1 : static_cast<int32_t>(e) + 1;
  if (n < 0 || n >= static_cast<int32_t>(points.size())) return false;  // field of view ends
  const Point2& pe = points[e];
  const Point2& pn = points[static_cast<uint16_t>(n)];
  const float re = range_m(pe);
  if (re > reach_m - params.end_range_margin_m) return false;  // the range cut it
  // The end is known only to the spacing of the line's points there: seen obliquely, the
  // true end can lie anywhere up to the next beam's landing point.
  if (line.points.size() >= 2) {
    const int32_t inner = at_first ? static_cast<int32_t>(e) + 1 : static_cast<int32_t>(e) - 1;
    const Point2& pi = points[static_cast<uint16_t>(inner)];
    const float sx = pi.x_m - pe.x_m;
    const float sy = pi.y_m - pe.y_m;
    if (sqrtf(sx * sx + sy * sy) > params.end_max_spacing_m) return false;
  }

  if (same_cluster(pe, pn, params)) {
    // Same cluster: a corner when the neighbouring line shares this point (split-and-merge
    // gives the split point to both pieces) and turns away.
    const int32_t kn = at_first ? static_cast<int32_t>(k) - 1 : static_cast<int32_t>(k) + 1;
    if (kn < 0 || kn >= static_cast<int32_t>(lines.size())) return false;
    const FittedLine& other = lines[static_cast<uint16_t>(kn)];
    const uint16_t shared =
        at_first ? static_cast<uint16_t>(other.points.end - 1) : other.points.begin;
    if (shared != e) return false;  // points without a line in between: unknown
    // A corner of the orthogonal floor plan: the neighbour passes the orthogonal fit as a
    // line of the other axis. A few points of a face seen edge-on do not: where the split
    // put them is a matter of noise (they mix with the last points of this line), so the
    // corner would move with the viewpoint.
    if (other.points.size() < params.line_min_points || other.length_m() < params.line_min_length_m) return false;
    const float tolerance_rad = orthogonal_tolerance_rad(params, other.points.size());
    return angle_between_rad(line, other) >= kHalfPi - tolerance_rad;
  }
  // A gap: an edge if the next beam hit something farther, and no beams are missing.
  const float bearing_gap_rad =
      fabsf(wrap_symmetric(atan2f(pn.y_m, pn.x_m) - atan2f(pe.y_m, pe.x_m), kTwoPi));
  if (bearing_gap_rad > params.end_max_bearing_gap_rad) return false;
  if (!(range_m(pn) > re + params.cluster_gap_m)) return false;  // nearer: an occluder
  // Farther, but on the line's own continuation: the same wall seen at a grazing angle,
  // where consecutive beams land farther apart than cluster_gap_m. The background behind a
  // real edge lies off the line.
  const float off_line_m = fabsf((pn.x_m - line.cx_m) * line.uy - (pn.y_m - line.cy_m) * line.ux);
  return off_line_m > params.cluster_gap_m;
}

}  // namespace

ScanLineEnds wall_ends(const ScanPoints& points, const ScanLines& lines, uint16_t k,
                       const SlamParams& params, float sensor_reach_m) {
  ScanLineEnds ends;
  if (k >= lines.size() || lines[k].points.size() == 0) return ends;
  const float reach_m = sensor_reach_m < params.max_range_used_m ? sensor_reach_m : params.max_range_used_m;
  ends.first_is_wall_end = is_wall_end(points, lines, k, true, params, reach_m);
  ends.last_is_wall_end = is_wall_end(points, lines, k, false, params, reach_m);
  return ends;
}

}  // namespace icam::slam
