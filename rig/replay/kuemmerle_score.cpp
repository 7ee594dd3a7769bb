#include "rig/replay/kuemmerle_score.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace rig::replay {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

// The pose of the scan nearest t, if within tolerance.
const Se2* pose_at(const std::vector<TimedPose>& poses, double t, double tolerance) {
  const auto it = std::lower_bound(poses.begin(), poses.end(), t,
                                   [](const TimedPose& p, double v) { return p.t_s < v; });
  const TimedPose* best = nullptr;
  if (it != poses.end()) best = &*it;
  if (it != poses.begin()) {
    const TimedPose* prev = &*(it - 1);
    if (best == nullptr || std::abs(prev->t_s - t) < std::abs(best->t_s - t)) best = prev;
  }
  if (best == nullptr || std::abs(best->t_s - t) > tolerance) return nullptr;
  return &best->pose;
}

// The median of values (mean of the two middle ones for an even count); values is reordered.
std::optional<double> median(std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const std::size_t mid = values.size() / 2;
  return values.size() % 2 == 1 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
}

std::vector<SpanScore> score_spans(const std::vector<RelationError>& errors, const std::vector<double>& edges_s) {
  std::vector<SpanScore> bins;
  double lower_s = 0.0;
  for (std::size_t k = 0; k <= edges_s.size(); ++k) {
    SpanScore b;
    b.min_span_s = lower_s;
    b.max_span_s = k < edges_s.size() ? edges_s[k] : std::numeric_limits<double>::infinity();
    lower_s = b.max_span_s;
    bins.push_back(b);
  }
  double total_m = 0.0;
  for (const RelationError& e : errors) total_m += e.trans_m;
  for (SpanScore& b : bins) {
    std::vector<double> trans;
    double sum_m = 0.0, sum_rad = 0.0;
    for (const RelationError& e : errors) {
      // The first bin includes a zero span (a relation within one scan).
      const bool above = e.span_s > b.min_span_s || (&b == &bins.front() && e.span_s >= b.min_span_s);
      if (!above || e.span_s > b.max_span_s) continue;
      trans.push_back(e.trans_m);
      sum_m += e.trans_m;
      sum_rad += e.rot_rad;
    }
    b.covered = trans.size();
    if (trans.empty()) continue;
    const double n = static_cast<double>(trans.size());
    b.trans_error_mean_m = sum_m / n;
    b.rot_error_mean_deg = sum_rad / n * kDegPerRad;
    b.trans_error_median_m = median(trans);
    b.share_of_trans_error = total_m > 0.0 ? sum_m / total_m : 0.0;
  }
  return bins;
}

}  // namespace

RelationError relation_error(const Se2& est_t1, const Se2& est_t2, const Relation& truth) {
  const Se2 est = ominus(est_t2, est_t1);  // pose(t1)^-1 ⊕ pose(t2)
  const Se2 e = ominus(est, Se2{truth.x_m, truth.y_m, truth.yaw_rad});
  RelationError r;
  r.trans_m = std::hypot(e.x_m, e.y_m);
  r.rot_rad = std::abs(wrap_pi(e.yaw_rad));
  return r;
}

Score score_relations(const std::vector<TimedPose>& poses, const std::vector<Relation>& relations,
                      const ScoreOptions& options) {
  Score s;
  s.relations = relations.size();
  for (std::size_t i = 0; i < relations.size(); ++i) {
    const Se2* a = pose_at(poses, relations[i].t1_s, options.match_tolerance_s);
    const Se2* b = pose_at(poses, relations[i].t2_s, options.match_tolerance_s);
    if (a == nullptr || b == nullptr) continue;
    RelationError e = relation_error(*a, *b, relations[i]);
    e.relation = i;
    e.span_s = std::abs(relations[i].t2_s - relations[i].t1_s);
    s.errors.push_back(e);
  }
  s.covered = s.errors.size();
  s.relations_covered = s.relations == 0 ? 0.0 : static_cast<double>(s.covered) / static_cast<double>(s.relations);
  if (s.errors.empty()) return s;
  const double n = static_cast<double>(s.errors.size());
  double st = 0, st2 = 0, sr = 0, sr2 = 0, mx = 0;
  for (const RelationError& e : s.errors) {
    st += e.trans_m;
    st2 += e.trans_m * e.trans_m;
    sr += e.rot_rad;
    sr2 += e.rot_rad * e.rot_rad;
    mx = std::max(mx, e.trans_m);
  }
  const double mt = st / n, mr = sr / n;
  s.trans_error_mean_m = mt;
  s.trans_error_std_m = std::sqrt(std::max(0.0, st2 / n - mt * mt));
  s.trans_error_max_m = mx;
  s.rot_error_mean_deg = mr * kDegPerRad;
  s.rot_error_std_deg = std::sqrt(std::max(0.0, sr2 / n - mr * mr)) * kDegPerRad;
  // The median: the mean is dominated by a few long relations after a drift or a heading
  // slip, the median says how the typical one fares.
  std::vector<double> trans;
  trans.reserve(s.errors.size());
  for (const RelationError& e : s.errors) trans.push_back(e.trans_m);
  s.trans_error_median_m = median(trans);
  s.by_span = score_spans(s.errors, options.span_edges_s);
  return s;
}

}  // namespace rig::replay
