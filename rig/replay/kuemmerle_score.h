// The benchmark of Kümmerle et al., "On measuring the accuracy of SLAM algorithms" (2009), as
// the datasets README defines it. For each relation (t1, t2, δ_true):
//   δ_est = pose(t1)^-1 ⊕ pose(t2)   (the estimated pose at t2 in the frame of the one at t1)
//   e     = δ_est ⊖ δ_true
//   translational error |trans(e)| [m], rotational error |angle(e)| [rad].
// The estimate at a time is the estimated pose of the scan whose timestamp lies within
// match_tolerance_s of it (relation times are scan ipc_timestamps to within 0.1 ms); a relation
// with no scan near t1 or t2 is not covered and does not enter the errors.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "rig/replay/relations.h"
#include "rig/replay/se2.h"

namespace rig::replay {

struct TimedPose {
  double t_s = 0.0;
  Se2 pose;
};

struct ScoreOptions {
  // A relation time and a scan time are the same instant when closer than this [s], > 0.
  double match_tolerance_s = 1e-4;
  // The relations' spans (t2 - t1) are also scored in bins up to each of these [s],
  // ascending, and one bin beyond the last: the short relations say how good the motion
  // estimate is, the long ones (revisits) how consistent the map is, and the mean mixes both
  // in the proportion the dataset happens to hold (ACES: 1,160 of 1,279 relations span
  // <= 2 s, but the 94 over 20 s carry most of the mean).
  std::vector<double> span_edges_s = {2.0, 20.0};
};

struct RelationError {
  std::size_t relation = 0;  // index into the relations
  double span_s = 0.0;       // t2 - t1
  double trans_m = 0.0;
  double rot_rad = 0.0;
};

// The relations whose span lies in (min_span_s, max_span_s] (max infinite for the last bin).
struct SpanScore {
  double min_span_s = 0.0;
  double max_span_s = 0.0;
  std::size_t covered = 0;
  // Over the bin's covered relations; empty when none is.
  std::optional<double> trans_error_mean_m;
  std::optional<double> trans_error_median_m;
  std::optional<double> rot_error_mean_deg;
  // The bin's share of the summed translational error of all covered relations, 0..1.
  double share_of_trans_error = 0.0;
};

struct Score {
  std::size_t relations = 0;
  std::size_t covered = 0;
  double relations_covered = 0.0;  // covered / relations, 0..1 (0 when there are none)
  // Over the covered relations; empty when none is covered.
  std::optional<double> trans_error_mean_m;
  std::optional<double> trans_error_std_m;  // population standard deviation
  std::optional<double> trans_error_max_m;
  std::optional<double> trans_error_median_m;
  std::optional<double> rot_error_mean_deg;
  std::optional<double> rot_error_std_deg;
  std::vector<RelationError> errors;  // one per covered relation, in relation order
  std::vector<SpanScore> by_span;     // ScoreOptions::span_edges_s's bins, shortest first
};

// The error of one relation with both estimates known.
RelationError relation_error(const Se2& est_t1, const Se2& est_t2, const Relation& truth);

// poses: sorted by time (the scans' order).
Score score_relations(const std::vector<TimedPose>& poses, const std::vector<Relation>& relations,
                      const ScoreOptions& options = {});

}  // namespace rig::replay
