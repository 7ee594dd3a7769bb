#include "target/slam/loop_closure.h"

#include <math.h>

namespace icam::slam {
namespace {

float min_f(float a, float b) { return a < b ? a : b; }
float max_f(float a, float b) { return a > b ? a : b; }

// Which sides of the vehicle (across the axis) the scan lines supporting a window lie on.
struct Sides {
  bool below = false;  // a supporting scan line on the negative side of the vehicle
  bool above = false;  // ... on the positive side
};
Sides sides_at(const Candidates& c, const OrthoLines& lines, float centre, float half) {
  Sides s;
  for (const Candidate& k : c) {
    if (fabsf(k.position_m - centre) > half) continue;
    if (lines[k.line].offset_m < 0.0f) s.below = true; else s.above = true;
  }
  return s;
}

// The scan lines with a candidate in a window, one bit each (kMaxScanLines of them).
struct LineSet {
  static constexpr uint16_t kWords = (kMaxScanLines + 31) / 32;
  uint32_t bits[kWords] = {};
  void add(uint16_t line) { bits[line / 32] |= 1u << (line % 32); }
  bool has(uint16_t line) const { return (bits[line / 32] >> (line % 32)) & 1u; }
};
LineSet lines_in(const Candidates& c, float centre, float half) {
  LineSet s;
  for (const Candidate& k : c) {
    if (fabsf(k.position_m - centre) <= half) s.add(k.line);
  }
  return s;
}
// Every scan line supporting the window at centre is also in `winner`.
bool only_winner_lines(const Candidates& c, float centre, float half, const LineSet& winner) {
  for (const Candidate& k : c) {
    if (fabsf(k.position_m - centre) <= half && !winner.has(k.line)) return false;
  }
  return true;
}

bool old_enough(const MapLine& m, const KeyframeChain& keyframes, const SlamParams& p) {
  if (keyframes.empty()) return false;
  const uint32_t seq = keyframes.unwrap(m.keyframe);
  return keyframes.newest_seq() - seq >= p.loop_min_age_keyframes;
}

}  // namespace

LoopMatch search_loop(const LoopQuery& q, const OrthoLines& lines, const LineMap& map,
                      const KeyframeChain& keyframes, const SlamParams& p, Candidates& scratch) {
  LoopMatch out;
  scratch.clear();
  // The position along the lines is as uncertain as the one across them.
  const float min_overlap_m = -p.loop_search_m;
  for (uint16_t i = 0; i < lines.size() && !out.candidates_full; ++i) {
    const OrthoLine& l = lines[i];
    if (l.axis != q.line_axis) continue;
    const float from = l.from_m + q.along_m;
    const float to = l.to_m + q.along_m;
    for (const MapLine& m : map) {
      if (m.axis != q.line_axis || !old_enough(m, keyframes, p)) continue;
      if (min_f(to, m.to_m) - max_f(from, m.from_m) < min_overlap_m) continue;
      const float position = m.offset_m - l.offset_m;
      if (fabsf(position - q.across_m) > p.loop_search_m) continue;
      const float weight = min_f(l.length_m(), m.length_m());
      if (!(weight > 0.0f)) continue;
      if (!scratch.push_back(Candidate{position, weight, i, false})) {
        out.candidates_full = true;
        break;
      }
    }
  }
  out.candidates = static_cast<uint16_t>(scratch.size());
  if (scratch.empty()) return out;

  const float half = p.mode_window_m;
  float best_weight = -1.0f;
  float best_pos = q.across_m;
  for (const Candidate& k : scratch) {
    const CandidateWindow w = window_at(scratch, k.position_m, half);
    if (w.weight_m > best_weight) {
      best_weight = w.weight_m;
      best_pos = k.position_m;
    }
  }
  CandidateWindow w = window_at(scratch, best_pos, half);
  w = window_at(scratch, w.mean_m, half);
  const Sides sides = sides_at(scratch, lines, w.mean_m, half);
  // The strongest rival: any position clearly apart from the winner (two windows away),
  // unless it is an alias (fewer lines, all of them the winner's: the same walls matched to
  // the wrong old wall, slam_params.h loop_ignore_alias_rivals).
  const LineSet winner_lines = lines_in(scratch, w.mean_m, half);
  float rival_m = 0.0f;
  for (const Candidate& k : scratch) {
    if (fabsf(k.position_m - w.mean_m) <= 2.0f * half) continue;
    const CandidateWindow r = window_at(scratch, k.position_m, half);
    if (p.loop_ignore_alias_rivals && r.lines < w.lines &&
        only_winner_lines(scratch, k.position_m, half, winner_lines)) {
      ++out.alias_rivals;
      continue;
    }
    rival_m = max_f(rival_m, r.weight_m);
  }
  out.correction_m = w.mean_m - q.across_m;
  out.support_m = w.support_m;
  out.lines = w.lines;
  out.both_sides = sides.below && sides.above;
  out.rival_ratio = w.weight_m > 0.0f ? rival_m / w.weight_m : 1.0f;
  const SupportAnchor a = newest_support_anchor(q.line_axis, w.mean_m, half, q.along_m, min_overlap_m, lines,
                                                map, keyframes);
  out.anchor_seq = a.seq;
  out.found = a.found && !out.candidates_full && w.support_m >= p.loop_min_support_m &&
              w.lines >= p.loop_min_lines && (out.both_sides || !p.loop_both_sides) &&
              out.rival_ratio <= p.loop_max_rival_ratio && fabsf(out.correction_m) >= p.loop_min_correction_m;
  return out;
}

void gate_by_drift(LoopMatch& m, bool world_x, float now_var_m2, const KeyframeChain& keyframes,
                   const SlamParams& p) {
  const float gathered_m2 = now_var_m2 - keyframes.variance_at(m.anchor_seq, world_x);
  m.drift_sigma_m = gathered_m2 > 0.0f ? sqrtf(gathered_m2) : 0.0f;
  if (m.found && p.loop_max_drift_sigmas > 0.0f && fabsf(m.correction_m) > p.loop_max_drift_sigmas * m.drift_sigma_m) {
    m.found = false;
    m.beyond_drift = true;
  }
}

SupportAnchor newest_support_anchor(Axis line_axis, float position_m, float half_width_m, float along_m,
                                    float min_overlap_m, const OrthoLines& lines, const LineMap& map,
                                    const KeyframeChain& keyframes) {
  SupportAnchor a;
  if (keyframes.empty()) return a;
  for (const OrthoLine& l : lines) {
    if (l.axis != line_axis) continue;
    const float from = l.from_m + along_m;
    const float to = l.to_m + along_m;
    for (const MapLine& m : map) {
      if (m.axis != line_axis) continue;
      if (min_f(to, m.to_m) - max_f(from, m.from_m) < min_overlap_m) continue;
      if (fabsf(m.offset_m - l.offset_m - position_m) > half_width_m) continue;
      const uint32_t seq = keyframes.unwrap(m.keyframe);
      if (!a.found || seq > a.seq) a.seq = seq;
      a.found = true;
    }
  }
  return a;
}

bool LoopTracker::confirm(const LoopMatch& m, const SlamParams& p) {
  if (!m.found) {
    streak_ = 0;
    return false;
  }
  if (streak_ > 0 && fabsf(m.correction_m - last_correction_m_) <= p.loop_persist_tolerance_m) {
    ++streak_;
  } else {
    streak_ = 1;
  }
  last_correction_m_ = m.correction_m;
  if (streak_ >= p.loop_persist_updates) {
    streak_ = 0;
    return true;
  }
  return false;
}

AxisCorrection loop_correction(const LoopMatch& m, bool world_x, float now_var_m2, const KeyframeChain& keyframes,
                               const ChainPins& pins) {
  AxisCorrection c;
  c.world_x = world_x;
  c.correction_m = m.correction_m;
  c.from_seq = pins.spread_from(world_x, m.anchor_seq);
  // The shares are counted from the pinned end: the keyframes just after it move little.
  c.from_var_m2 = keyframes.variance_at(c.from_seq, world_x);
  c.now_var_m2 = now_var_m2;
  return c;
}

uint16_t back_correct(const AxisCorrection& c, KeyframeChain& keyframes, LineMap& map) {
  uint16_t moved = 0;
  for (uint16_t i = 0; i < map.size(); ++i) {
    const MapLine& m = map[i];
    const uint32_t seq = keyframes.unwrap(m.keyframe);
    if (seq <= c.from_seq) continue;
    const float d = c.at(keyframes.variance_at(seq, c.world_x));
    if (d == 0.0f) continue;
    // Lines parallel to y sit at an x offset; lines parallel to x run along x.
    const bool across = (m.axis == Axis::kY) == c.world_x;
    map.shift(i, across ? d : 0.0f, across ? 0.0f : d);
    ++moved;
  }
  keyframes.apply(c);
  return moved;
}

}  // namespace icam::slam
