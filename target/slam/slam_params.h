// The orthogonal SLAM's parameter table (paper, section 4, and DESIGN.md "The firmware"):
// every decision variable with its unit, default and sensible range, plus the fixed
// capacities that size the board's RAM (OrthoSlam is about 24 KiB with these, the scan's
// points not included: they live in the caller's buffer, scan_points.h; the SlamMemory
// test prints the figure).
#pragma once
#include <stdint.h>

#include "target/slam/angles.h"

namespace icam::slam {

// ---- capacities (compile time: they size the RAM) ----
// Clusters of one scan; the rest of a scan beyond the last cluster is dropped and reported.
constexpr uint16_t kMaxClusters = 160;
// Lines extracted from one scan (split-and-merge output) and orthogonal lines kept.
constexpr uint16_t kMaxScanLines = 160;
// Lines of the global map (the mission needs at least 500).
constexpr uint16_t kMaxMapLines = 512;
// Candidate displacements per axis in one motion estimate.
constexpr uint16_t kMaxCandidates = 256;
// Ids per list of the change journal of one map update.
constexpr uint16_t kMaxJournalIds = 160;
// Keyframes of the loop closing's pose chain (keyframes.h; 20 B each): one per map update
// (1 Hz on the board); when full, every other one is dropped, so the chain covers the whole
// flight at a coarser spacing (64: the first minute at 1 s, a 480 s mission at 8 s, ACES's
// 1,366 s at 32 s). 1.3 KiB of the board's RAM, which is within 6 KiB of its 64 KiB.
constexpr uint16_t kMaxKeyframes = 64;
// Entries of the orthogonal fit's tolerance table (fig. 7 of the paper).
constexpr uint8_t kToleranceSteps = 6;

enum class Prediction : uint8_t {
  kZeroMotion,        // an axis without a measurement keeps the last position
  kConstantVelocity,  // ... or moves on at the last estimated velocity
};

struct SlamParams {
  // --- 2. preprocessing ---
  // Points farther than this are not used [m], 1 .. 30. A 0.5 deg heading error moves a
  // point 10 m away by 9 cm across the beam, which for a wall seen obliquely is an offset
  // error beyond the map's budget; such lines are dropped by max_beam_offset_error_m. A wall
  // faced head-on is measured along the beams, so the far end of a corridor still fixes the
  // position along it: with 12 m here, exp2's take-off (no wall across the corridor within
  // 12 m) left x unmeasured and the map 2.7 m off; with 25 m the end wall 22 m away is used.
  // 30 m is the UTM-30LX's whole reach (its detection limit): a cut below it only throws away
  // walls faced head-on, which are precise at any range (the oblique far ones are dropped by
  // max_beam_offset_error_m). The office's end wall is 30 m from the start: with 25 m it
  // entered the map only 5 m into the corridor, at a position estimate already dead-reckoned.
  float max_range_used_m = 30.0f;


  // --- 3. clustering ---
  // q: a new cluster starts where consecutive points are farther apart [m], 0.1 .. 1.
  float cluster_gap_m = 0.30f;
  // Adaptive breakpoint: consecutive points also stay together while they are no farther
  // apart than a surface seen at this incidence would put them [rad], 0 .. 30 deg (0: only
  // cluster_gap_m). 1 deg beams land 0.35 m apart on a wall 20 m away seen head-on.
  float breakpoint_incidence_rad = deg_to_rad(45.0f);
  // Clusters with fewer points are dropped (isolated echoes, mixed pixels), 1 .. 20.
  uint16_t cluster_min_points = 4;

  // --- 4. split-and-merge ---
  // A segment splits at its farthest point when that is farther from the chord [m], 0.01 .. 0.2.
  float split_threshold_m = 0.05f;
  // Two neighbouring lines merge when their touch point is closer than this to the line
  // from the first one's start to the second one's end [m], 0.01 .. 0.2.
  float merge_threshold_m = 0.05f;
  // A split leaves at least this many points in each piece, 2 .. 10: a piece of two or
  // three noisy points has no direction, so it could never merge back.
  uint16_t split_min_points = 4;
  // The chord's end points are the mean of this many points at each end (range noise must
  // not tilt the chord), 1 .. 5; the merge's touch point is the mean of the junction and this
  // many points on each side of it.
  uint8_t chord_end_points = 2;

  // --- 5. orthogonal fit ---
  // Lines whose offset the beam width can move by more than this are dropped [m], 0.01 ..
  // 1: range x beam step x cos(incidence) (orthogonal_fit.h). With 1 deg values a side
  // wall is kept up to about 6 m ahead, a wall faced head-on at any range.
  float max_beam_offset_error_m = 0.10f;
  // Lines seen at a smaller incidence (almost along the beams) are dropped [rad], 0 .. 30 deg.
  float min_incidence_rad = deg_to_rad(5.0f);
  // Lines with fewer points are dropped before the fit (the table's minimum), 3 .. 50.
  uint16_t line_min_points = 6;
  // Lines shorter than this are dropped [m], 0.05 .. 1.
  float line_min_length_m = 0.20f;
  // Angle tolerance to the nearest axis as a function of the line's number of points:
  // from tolerance_points[k] points on, the tolerance is tolerance_rad[k] (a falling step
  // function like the paper's fig. 7: many points give an accurate direction, so a long
  // line far off an axis is not a wall of the floor plan).
  uint16_t tolerance_points[kToleranceSteps] = {6, 10, 20, 40, 80, 160};
  float tolerance_rad[kToleranceSteps] = {deg_to_rad(10.0f), deg_to_rad(8.0f), deg_to_rad(6.0f),
                                          deg_to_rad(4.0f),  deg_to_rad(3.0f), deg_to_rad(2.5f)};

  // --- 6. motion estimate ---
  // Bound of the vehicle's speed [m/s], 0.1 .. 5: candidates farther from the last pose than
  // max_speed_mps * dt + match_margin_m are impossible.
  float max_speed_mps = 1.0f;
  // Margin added to the bound (map and line errors) [m], 0.05 .. 1.
  float match_margin_m = 0.20f;
  // While an axis goes unmeasured its position is dead reckoning, and its error grows by
  // about this much per second (the prediction's speed error) [m/s], 0 .. 0.5; the bound of
  // that axis widens accordingly, so walls seen again after a featureless stretch can still
  // pull the pose back (loop closing after drift).
  float unmeasured_growth_mps = 0.05f;
  // The bound never exceeds this [m] (after a long pause the search stays local), 0.2 .. 5.
  float max_search_m = 1.5f;
  // A new line and a map line must overlap along their axis by at least this [m] (negative:
  // a gap up to its size is allowed), -1 .. 1. The along-axis position is itself uncertain.
  float match_min_overlap_m = -0.20f;
  // Candidates closer than this to each other vote together (bin width of the mode) [m], 0.01 .. 0.2.
  float mode_window_m = 0.05f;
  // An axis is measured only when the winning displacement is supported by at least this
  // length of new lines [m], 0.1 .. 5; otherwise it keeps its prediction.
  float min_support_m = 0.60f;
  // ... but only this much when every candidate of the axis agrees with the winner (a single
  // position within the bound, so no rival a short line could be matched to by mistake)
  // [m], 0.1 .. 5 (at min_support_m or above: no exception). The office mission's take-off:
  // the only wall across the corridor in view is a 0.34-0.50 m piece of the end wall behind,
  // cut by the field of view; below 0.6 m the position along the corridor went unmeasured
  // while the vehicle accelerated, and every wall mapped after that was 1.7 m off. 0.3 m
  // keeps a margin below that piece and stays above line_min_length_m (together with the
  // 30 m reach: office map mean error 1.52 -> 0.026 m; neither alone passes).
  float min_support_unambiguous_m = 0.30f;
  // Wall ends measure the position along a wall: where a scan line ends at a real end of
  // the wall (a corner, or an edge with the background farther behind it) and the map line
  // of that wall has a real end there too, the difference is a candidate for the axis along
  // the line, of this weight [m of line support], 0 .. 5 (0: ends are not used). At 0.6 one
  // matched end alone measures the axis (min_support_m): in a corridor whose walls run
  // along the flight, the ends of the side walls (an opening, a corner at the far end) are
  // what fixes the position along it. Off by default, measured (tests/target/slam
  // wall_ends_test, missions): at 0.6 the synthetic loops improve (SICK 180 deg 8 m: map
  // mean error 0.015 m, max 0.081 m) and a corridor's take-off drift falls from 0.32 to
  // 0.02 m, exp1 and ACES are unchanged; the board's 1 deg beams (MD cluster 4) are too
  // coarse for ends beyond about 3 m (end_max_spacing_m), so exp2's take-off is not helped.
  // The office mission ran away with ends on (36 m once; 0.60 m map mean with jumps of 3 m
  // on the way back at the far-wall defaults): the jumps came from the velocity taught by
  // a correction after a measurement gap (now the mean over the gap, ortho_slam.cpp), not
  // from the ends; with that fixed the office flies the same with ends on or off (map mean
  // 0.026 m, max 0.043 m). Still off: not re-measured on the loops and real logs since.
  float end_weight_m = 0.0f;
  // A scan line and a map line are the same wall for an end match when their offsets
  // (the scan line placed by the predicted pose) differ by less than this [m], 0.02 .. 0.5.
  float end_offset_tolerance_m = 0.15f;
  // A line's end at a gap in the scan is a real wall end only when the next point is
  // farther from the sensor by more than cluster_gap_m (the background shows past the
  // edge; a nearer one is an occluder) and its bearing is at most this far [rad], 0.1 .. 10
  // deg: beams lost in between (no return) could hide the wall going on.
  float end_max_bearing_gap_rad = deg_to_rad(2.0f);
  // An end within this of the reach (max_range_used_m, or the sensor's largest range when
  // that is shorter) is where the range cut the wall, not its end
  // [m], 0 .. 5.
  float end_range_margin_m = 0.5f;
  // A line's end counts only where its points are at most this far apart [m], 0.01 .. 0.5:
  // the true end lies somewhere up to the next beam's landing point, so a wall seen at a
  // grazing angle (points far apart along it) has no precise end.
  float end_max_spacing_m = 0.05f;
  // Map line ends closer than this are the same end when lines merge [m], 0.02 .. 0.5.
  float end_merge_m = 0.15f;
  // Prediction of an axis without measurement.
  Prediction prediction = Prediction::kConstantVelocity;
  // A motion prior (OrthoSlam::step with a MotionPrior, e.g. a wheeled robot's odometry)
  // may be wrong by this share of its displacement on each axis, 0 .. 1: with a prior the
  // search of an axis is centred on the prior's prediction and spans match_margin_m plus
  // this share of the prior's move along the axis (plus the unmeasured growth), instead of
  // max_speed_mps * dt around the last pose. Wheel odometry slips by a few per cent; 0.2
  // leaves room for a turn on the spot whose heading is a little off.
  float motion_prior_error_per_m = 0.20f;
  // Low-pass gain of the velocity estimate per step, 0 .. 1 (1 = last step only).
  float velocity_gain = 0.5f;
  // Time steps longer than this count as this long [s], 0.2 .. 10: a pause (or a clock
  // that jumped) must not turn a velocity into a leap. A clock running backwards counts 0.
  float max_step_dt_s = 2.0f;

  // --- 7. map update and optimisation ---
  // Parallel lines merge when their offsets differ by less than this [m], 0.02 .. 0.3.
  float map_merge_offset_m = 0.10f;
  // ... and the gap between their extents is below this (negative: overlap) [m], 0 .. 0.5.
  float map_merge_gap_m = 0.10f;
  // Whether a merge may stretch a map line while the position along it is only predicted
  // (that axis unmeasured). false: a drifting prediction cannot push walls past their ends
  // (with a 4 m scanner this cut the worst map error from 0.54 to 0.16 m), but a corridor
  // flown without any along-measurement stops growing until something measures it again.
  bool extend_when_unmeasured = false;
  // A map line the scan sees through (see_through.h; the SLAM board's map at flight
  // altitude): a ray that crosses the line within its extent and ends more than this beyond
  // it [m], 0.05 .. 2 (above the range noise and the line's own spread) ...
  float see_through_margin_m = 0.30f;
  // ... at least this many such rays, 1 .. 100, and more of them than rays ending on the
  // line, and the line is not there at this height (clutter the laser saw from the ground).
  uint16_t see_through_min_rays = 3;

  // --- 8. loop closing and back-correction (loop_closure.h, keyframes.h) ---
  // Off: no keyframes, no loop search, no back-correction (the paper's SLAM). Off on the
  // board (the missions have not been flown with it); on in rig/replay's real_log_options
  // (8 m search): with the logged odometry a gain on ACES and MIT CSAIL, without it about
  // neutral and chaotic in its parameters (rig/replay/README.md "Loop closing").
  bool loop_closing = false;
  // Uncertainty gathered per second by an axis measured against the map [m/s], 0 .. 0.5
  // (an unmeasured axis gathers unmeasured_growth_mps): the back-correction gives each
  // stretch its share of the correction by the variance gathered, (growth)^2 x dt, so at
  // 0.005 against 0.05 a dead-reckoned second takes 100 times a measured one's share.
  float keyframe_measured_growth_mps = 0.005f;
  // A map line is old (the loop search matches only old ones) when its keyframe is at least
  // this many keyframes before the newest [keyframes], 2 .. 1000: the recent lines are
  // mapped at the drifted pose and agree with it whatever the drift.
  uint16_t loop_min_age_keyframes = 30;
  // Half width of the loop search around the current estimate [m], 0.5 .. 20 (beyond
  // max_search_m: a loop that comes back further off than that never closes otherwise).
  float loop_search_m = 5.0f;
  // A loop needs at least this length of scan lines agreeing on it [m], 0.3 .. 20 ...
  float loop_min_support_m = 2.0f;
  // ... from at least this many scan lines, 1 .. 20 ...
  uint16_t loop_min_lines = 2;
  // ... on both sides of the vehicle across the axis (walls left and right), when true ...
  bool loop_both_sides = true;
  // ... no rival position with more than this share of the winner's weight, 0 .. 1 (a
  // corridor of identical doors fits several positions) ...
  float loop_max_rival_ratio = 0.5f;
  // A rival window whose scan lines all support the winner too, and fewer of them, is an
  // alias, not a rival, when true: in a corridor each wall's scan line also fits the
  // opposite old wall, one corridor width off, so with one line a side every true revisit
  // had a rival of exactly half the winner's weight (ACES: 0.50-0.52, refused). A rival
  // with a line of its own (one the winner leaves unexplained) always counts.
  bool loop_ignore_alias_rivals = true;
  // ... a correction within this many standard deviations of the drift the chain gathered
  // since the old lines' keyframe (keyframes.h variances), 0 (off) .. 100: a loop far beyond
  // what the chain can have drifted is another place that looks alike (ACES with odometry:
  // -3.5 m at 20 sigma). 5, not the textbook 3: the variances are a rough model (CSAIL's
  // true closures with odometry are at 3.2 sigma) ...
  float loop_max_drift_sigmas = 5.0f;
  // ... and a correction of at least this [m], 0.02 .. 2 (smaller ones are the motion
  // estimate's business).
  float loop_min_correction_m = 0.15f;
  // The same correction, within loop_persist_tolerance_m [m] (0.01 .. 1), at this many map
  // updates in a row, 1 .. 20, before it is applied.
  uint8_t loop_persist_updates = 3;
  float loop_persist_tolerance_m = 0.15f;
  // A measurement of the motion estimate that jumps by at least this from its prediction
  // [m], 0.02 .. 2, onto map lines older than loop_min_age_keyframes is a loop closed
  // within the normal search (an axis measured again after dead reckoning): it is spread
  // back over the keyframes like a detected loop.
  float backcorrect_min_jump_m = 0.10f;
  // A closed loop pins the chain where it closed, when true: a later correction of the same
  // axis is spread only over the keyframes after the last closure (or after its own old
  // lines' keyframe, when newer). The 1-D chain is then pinned at both ends of each stretch
  // between closures instead of being bent again through a stretch an earlier loop already
  // tied to the map: on ACES with odometry a closure anchored 900 keyframes back otherwise
  // moved an earlier closure's revisit 0.4 m off the place it had been put on.
  bool loop_pin_at_last_closure = true;
  // ... and so does a map update whose measurement of the axis rests on old lines only
  // (anchored at least loop_min_age_keyframes back), when true: the motion estimate put the
  // pose on the old map there without a loop (a revisit within the normal search). On ACES
  // with odometry, without it a later loop bent the stretches of earlier revisits and the
  // corrected trajectory was worse than the online one (0.093 against 0.086 m); with it
  // 0.066 against 0.072 m (rig/replay/README.md "Loop closing").
  bool loop_pin_at_old_lines = true;
};

// Angle tolerance of the orthogonal fit for a line of `points` points; 0 below the table's
// first entry (the line is dropped).
inline float orthogonal_tolerance_rad(const SlamParams& p, uint16_t points) {
  float tol = 0.0f;
  for (uint8_t k = 0; k < kToleranceSteps; ++k) {
    if (points >= p.tolerance_points[k]) tol = p.tolerance_rad[k];
  }
  return tol;
}

}  // namespace icam::slam
