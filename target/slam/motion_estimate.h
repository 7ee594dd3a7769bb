// Step 6: the motion estimate in one step, per axis. The scan's lines are all parallel to a
// world axis, so the vehicle's position separates: lines parallel to x measure y, lines
// parallel to y measure x. For one axis, every pair (new line, map line) of that
// orientation whose extents overlap gives a candidate position of the vehicle; candidates
// farther from the last position than the vehicle can have moved are impossible. The
// accumulation point of the rest (the candidate with the most line length within
// mode_window_m, refined by the weighted mean of its neighbours) is the measurement. The
// match uses every map line, the oldest included: when the vehicle comes back to a place
// mapped long ago, those lines pull the pose back (loop closing). An axis whose winning
// support is below min_support_m is not measured: it keeps its prediction, so a long
// featureless corridor does not turn noise into motion along it; when all candidates agree
// (no rival position within the bound) min_support_unambiguous_m suffices. Lines along the
// axis add candidates where their real wall ends (wall_ends.h) match the map's: in a
// corridor the ends of its side walls are what measures the position along it.
#pragma once
#include <stdint.h>

#include "protocol/common/fixed_vector.h"
#include "target/slam/map_line.h"
#include "target/slam/orthogonal_fit.h"
#include "target/slam/slam_params.h"

namespace icam::slam {

struct AxisEstimate {
  bool constrained = false;
  float position_m = 0.0f;  // the predicted one when not constrained
  float support_m = 0.0f;   // length of new lines agreeing with the winner
  uint16_t candidates = 0;
  uint16_t end_candidates = 0;  // of them, from matched wall ends
  // The winner rests on wall ends alone (no line across the axis agreed): a position fix
  // good to the beam spacing, too coarse to difference into a velocity.
  bool ends_only = false;
  uint16_t matched_lines = 0;  // new lines agreeing with the winner
  // Every candidate of the axis lies in the winner's window (no rival position within the
  // bound): measured from min_support_unambiguous_m on instead of min_support_m.
  bool unambiguous = false;
  bool candidates_full = false;  // more candidates than kMaxCandidates (the rest ignored)
};

struct AxisQuery {
  Axis line_axis = Axis::kX;   // lines parallel to this axis; they measure the other one
  float last_across_m = 0.0f;  // last estimated position across the lines
  float predicted_across_m = 0.0f;
  float predicted_along_m = 0.0f;  // position along the lines (places their extents, and
                                   // the offsets of the lines whose ends are matched)
  float bound_m = 0.0f;            // largest possible move since the last estimate
};

struct Candidate {
  float position_m;
  float weight_m;
  uint16_t line;  // index of the new line
  bool wall_end;  // from matched wall ends (else from the offsets of a line pair)
};
using Candidates = icam::FixedVector<Candidate, kMaxCandidates>;

// What the candidates within a window around one position add up to (the accumulation
// point's support; the loop search, loop_closure.h, weighs its windows the same way).
struct CandidateWindow {
  float mean_m = 0.0f;
  float weight_m = 0.0f;   // all candidates in the window
  float support_m = 0.0f;  // each new line counted once (its best candidate in the window)
  float offset_weight_m = 0.0f;  // of weight_m, from line offsets (not wall ends)
  uint16_t lines = 0;
  uint16_t candidates = 0;  // candidates inside the window
};

// Candidates within half_width of centre; c is grouped by new line (as estimate_axis and
// search_loop generate it), so a line matching two map lines in the window counts once.
CandidateWindow window_at(const Candidates& c, float centre, float half_width);

// map[0..map_count) the global map; scratch holds the candidates (caller-owned, reused).
AxisEstimate estimate_axis(const AxisQuery& query, const OrthoLines& lines, const MapLine* map,
                           uint16_t map_count, const SlamParams& params, Candidates& scratch);

}  // namespace icam::slam
