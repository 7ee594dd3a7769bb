// Loop closing with back-correction of the map (per axis: headings are absolute mod 90 deg,
// so the two position axes are independent 1-D problems).
//
// Detection (search_loop): at a map update, the scan's lines are matched against the *old*
// map lines only (anchored at least loop_min_age_keyframes keyframes ago) over a wide window
// (loop_search_m, beyond the motion estimate's max_search_m), along-axis overlap relaxed by
// the same amount (the other axis may be as far off). The accumulation point of the
// candidates (as motion_estimate.h) is a loop only with strong, unambiguous support: at
// least loop_min_support_m of scan lines, loop_min_lines of them, lines on both sides of the
// vehicle (optional), no rival position with more than loop_max_rival_ratio of the winner's
// weight, a correction of at least loop_min_correction_m, and (LoopTracker) the same
// correction within loop_persist_tolerance_m at loop_persist_updates map updates in a row.
// A wrong closure is far worse than none: every test rejects, none accepts alone.
//
// Back-correction (back_correct): the correction pins the current pose to the old lines and
// is spread over the keyframes after the newest keyframe those old lines were anchored to
// (the chain's other pinned end), each by its share of the variance gathered since
// (keyframes.h); every map line anchored in that stretch moves with its keyframe: its offset
// for lines across the axis, its extent for lines along it. Moved lines are marked changed,
// so the map's optimisation merges the ones that now coincide and telemetry sends them.
#pragma once
#include <stdint.h>

#include "target/slam/keyframes.h"
#include "target/slam/line_map.h"
#include "target/slam/motion_estimate.h"
#include "target/slam/orthogonal_fit.h"
#include "target/slam/slam_params.h"

namespace icam::slam {

struct LoopQuery {
  Axis line_axis = Axis::kX;  // lines parallel to this axis measure the other one
  float across_m = 0.0f;      // the current estimate of the measured axis
  float along_m = 0.0f;       // ... and of the other one (places the lines' extents)
};

struct LoopMatch {
  bool found = false;          // support, lines, sides, rival and size tests all passed
  float correction_m = 0.0f;   // winner - across_m
  float support_m = 0.0f;      // scan line length agreeing with the winner
  uint16_t lines = 0;          // scan lines agreeing with it
  bool both_sides = false;     // some on either side of the vehicle
  float rival_ratio = 0.0f;    // best rival window's weight / the winner's
  uint16_t alias_rivals = 0;   // rival candidates whose window was an alias (not counted)
  // Set by gate_by_drift: the standard deviation of the drift gathered since anchor_seq
  // (keyframes.h), and whether the correction was refused as beyond loop_max_drift_sigmas of it.
  float drift_sigma_m = 0.0f;
  bool beyond_drift = false;
  uint16_t candidates = 0;
  uint32_t anchor_seq = 0;     // newest keyframe of the old map lines supporting the winner
  bool candidates_full = false;
};

// The wide search over the old part of the map. scratch: reused candidates.
LoopMatch search_loop(const LoopQuery& q, const OrthoLines& lines, const LineMap& map,
                      const KeyframeChain& keyframes, const SlamParams& params, Candidates& scratch);

// The drift gate: the chain gathered a variance of now_var_m2 minus the variance at
// m.anchor_seq since the old lines were mapped; a correction beyond loop_max_drift_sigmas
// standard deviations of it is another place that looks alike, not this one come back
// (m.found cleared, m.beyond_drift set). Sets m.drift_sigma_m either way.
void gate_by_drift(LoopMatch& m, bool world_x, float now_var_m2, const KeyframeChain& keyframes,
                   const SlamParams& params);

// The newest keyframe among the map lines that put a scan line of line_axis within
// half_width_m of position_m (the lines a motion estimate's winner rests on); min_overlap_m
// as the motion estimate's. found false: none.
struct SupportAnchor {
  bool found = false;
  uint32_t seq = 0;
};
SupportAnchor newest_support_anchor(Axis line_axis, float position_m, float half_width_m, float along_m,
                                    float min_overlap_m, const OrthoLines& lines, const LineMap& map,
                                    const KeyframeChain& keyframes);

// Persistence of a loop over map updates (one per axis).
class LoopTracker {
 public:
  void reset() { streak_ = 0; }
  // One map update's match; true when the correction has now been seen
  // loop_persist_updates times in a row (the tracker then starts over).
  bool confirm(const LoopMatch& m, const SlamParams& params);
  uint8_t streak() const { return streak_; }

 private:
  uint8_t streak_ = 0;
  float last_correction_m_ = 0.0f;
};

// Per axis, the newest keyframe whose pose was put on the old map: by a closed loop, or by
// a map update's measurement resting on old lines only (slam_params.h
// loop_pin_at_last_closure, loop_pin_at_old_lines). A later correction of that axis is
// spread only after it: the stretch up to there is tied to the map, and bending it again
// would undo what the earlier loop, or the old lines, put right.
class ChainPins {
 public:
  void reset() { x_seq_ = y_seq_ = 0; }
  void tie(bool world_x, uint32_t seq) { (world_x ? x_seq_ : y_seq_) = seq; }
  uint32_t tied(bool world_x) const { return world_x ? x_seq_ : y_seq_; }
  // The chain's pinned end for a correction of that axis resting on old lines of keyframe
  // from_seq: the newer of the two.
  uint32_t spread_from(bool world_x, uint32_t from_seq) const {
    const uint32_t t = tied(world_x);
    return t > from_seq ? t : from_seq;
  }

 private:
  uint32_t x_seq_ = 0;
  uint32_t y_seq_ = 0;
};

// The correction a confirmed loop applies to one axis: m.correction_m spread after the
// newer of m.anchor_seq and the axis's last tie (pins), each keyframe by its share of the
// variance gathered since that pinned end (now_var_m2: the variance at the current pose).
AxisCorrection loop_correction(const LoopMatch& m, bool world_x, float now_var_m2, const KeyframeChain& keyframes,
                               const ChainPins& pins);

// Moves the keyframes and the map lines anchored after c.from_seq by their share of c
// (keyframes.h); returns the map lines moved.
uint16_t back_correct(const AxisCorrection& c, KeyframeChain& keyframes, LineMap& map);

}  // namespace icam::slam
