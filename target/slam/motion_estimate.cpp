#include "target/slam/motion_estimate.h"

#include <math.h>

namespace icam::slam {
namespace {

float min_f(float a, float b) { return a < b ? a : b; }
float max_f(float a, float b) { return a > b ? a : b; }

}  // namespace

CandidateWindow window_at(const Candidates& c, float centre, float half_width) {
  CandidateWindow w;
  float sum = 0.0f;
  int32_t last_line = -1;
  float last_line_weight = 0.0f;
  for (const Candidate& k : c) {
    if (fabsf(k.position_m - centre) > half_width) continue;
    ++w.candidates;
    w.weight_m += k.weight_m;
    if (!k.wall_end) w.offset_weight_m += k.weight_m;
    sum += k.weight_m * k.position_m;
    if (static_cast<int32_t>(k.line) != last_line) {
      w.support_m += last_line_weight;
      last_line = k.line;
      last_line_weight = k.weight_m;
      ++w.lines;
    } else if (k.weight_m > last_line_weight) {
      last_line_weight = k.weight_m;
    }
  }
  w.support_m += last_line_weight;
  w.mean_m = w.weight_m > 0.0f ? sum / w.weight_m : centre;
  return w;
}

AxisEstimate estimate_axis(const AxisQuery& q, const OrthoLines& lines, const MapLine* map,
                           uint16_t map_count, const SlamParams& params, Candidates& scratch) {
  AxisEstimate est;
  est.position_m = q.predicted_across_m;
  scratch.clear();
  for (uint16_t i = 0; i < lines.size(); ++i) {
    const OrthoLine& l = lines[i];
    if (l.axis != q.line_axis) continue;
    const float from = l.from_m + q.predicted_along_m;
    const float to = l.to_m + q.predicted_along_m;
    for (uint16_t j = 0; j < map_count; ++j) {
      const MapLine& m = map[j];
      if (m.axis != q.line_axis) continue;
      const float overlap = min_f(to, m.to_m) - max_f(from, m.from_m);
      if (overlap < params.match_min_overlap_m) continue;
      // The vehicle position that puts the new line on the map line.
      const float position = m.offset_m - l.offset_m;
      if (fabsf(position - q.last_across_m) > q.bound_m) continue;
      const float weight = min_f(l.length_m(), m.length_m());
      if (!(weight > 0.0f)) continue;
      if (!scratch.push_back(Candidate{position, weight, i, false})) {
        est.candidates_full = true;
        break;
      }
    }
    if (est.candidates_full) break;
  }
  // Wall ends: lines along the measured axis whose real ends match real ends of the same
  // wall in the map (same offset, placed by the prediction across them).
  if (params.end_weight_m > 0.0f && !est.candidates_full) {
    for (uint16_t i = 0; i < lines.size(); ++i) {
      const OrthoLine& l = lines[i];
      if (l.axis == q.line_axis || l.wall_ends == 0) continue;
      const float offset = l.offset_m + q.predicted_along_m;
      for (uint16_t j = 0; j < map_count; ++j) {
        const MapLine& m = map[j];
        if (m.axis == q.line_axis || (m.wall_ends & l.wall_ends) == 0) continue;
        if (!(fabsf(m.offset_m - offset) < params.end_offset_tolerance_m)) continue;
        for (uint8_t end = kFromIsWallEnd; end <= kToIsWallEnd; end = static_cast<uint8_t>(end << 1)) {
          if ((m.wall_ends & l.wall_ends & end) == 0) continue;
          const float position = end == kFromIsWallEnd ? m.from_m - l.from_m : m.to_m - l.to_m;
          if (fabsf(position - q.last_across_m) > q.bound_m) continue;
          if (!scratch.push_back(Candidate{position, params.end_weight_m, i, true})) {
            est.candidates_full = true;
            break;
          }
          ++est.end_candidates;
        }
        if (est.candidates_full) break;
      }
      if (est.candidates_full) break;
    }
  }
  est.candidates = static_cast<uint16_t>(scratch.size());
  if (scratch.empty()) return est;

  // Accumulation point: the candidate with the most weight around it; ties go to the one
  // nearer the prediction.
  const float half = params.mode_window_m;
  float best_weight = -1.0f;
  float best_pos = q.predicted_across_m;
  for (const Candidate& k : scratch) {
    const CandidateWindow w = window_at(scratch, k.position_m, half);
    const bool nearer =
        fabsf(k.position_m - q.predicted_across_m) < fabsf(best_pos - q.predicted_across_m);
    if (w.weight_m > best_weight || (w.weight_m == best_weight && nearer)) {
      best_weight = w.weight_m;
      best_pos = k.position_m;
    }
  }
  // Refinement: the weighted mean of the window, re-centred once on itself.
  CandidateWindow w = window_at(scratch, best_pos, half);
  w = window_at(scratch, w.mean_m, half);
  est.support_m = w.support_m;
  est.matched_lines = w.lines;
  // min_support_m guards against a short line choosing between rival positions (along a
  // corridor of doors a short piece of wall fits several places). When every candidate of
  // the axis agrees there is no choice to get wrong, and a short wall that passed the
  // orthogonal fit is as precise a measurement as a long one: the only wall across a
  // corridor within reach at take-off may be a corner piece at the edge of the field of view.
  est.unambiguous = w.candidates == scratch.size();
  const float needed_m = est.unambiguous && params.min_support_unambiguous_m < params.min_support_m
                             ? params.min_support_unambiguous_m
                             : params.min_support_m;
  if (w.support_m >= needed_m && w.weight_m > 0.0f) {
    est.constrained = true;
    est.position_m = w.mean_m;
    est.ends_only = !(w.offset_weight_m > 0.0f);
  }
  return est;
}

}  // namespace icam::slam
