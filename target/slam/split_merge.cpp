#include "target/slam/split_merge.h"

namespace icam::slam {
namespace {

// Depth of the split stack; a segment that would need more is kept unsplit (and the
// extraction reported full). log2(kFullScanPoints) levels would do for balanced splits.
constexpr uint16_t kSplitStackDepth = 48;

// Mean of `count` points from index `from` in direction `step` (chord ends robust to noise).
Point2 mean_point(const ScanPoints& points, uint16_t from, int16_t step, uint16_t count) {
  Point2 m;
  for (uint16_t k = 0; k < count; ++k) {
    const Point2& p = points[static_cast<uint16_t>(from + step * static_cast<int16_t>(k))];
    m.x_m += p.x_m;
    m.y_m += p.y_m;
  }
  m.x_m /= static_cast<float>(count);
  m.y_m /= static_cast<float>(count);
  return m;
}

// The point farthest from the chord of r, at least min_piece - 1 points from either end
// (so both pieces keep min_piece points); returns its distance, -1 when r is too short.
float farthest_point(const ScanPoints& points, IndexRange r, uint8_t end_points,
                     uint16_t min_piece, uint16_t& at) {
  uint16_t k = end_points;
  if (k < 1) k = 1;
  if (2 * k > r.size()) k = static_cast<uint16_t>(r.size() / 2 > 0 ? r.size() / 2 : 1);
  const Point2 a = mean_point(points, r.begin, +1, k);
  const Point2 b = mean_point(points, static_cast<uint16_t>(r.end - 1), -1, k);
  float best = -1.0f;
  at = r.begin;
  const uint16_t margin = min_piece > 1 ? static_cast<uint16_t>(min_piece - 1) : 1;
  for (uint16_t i = static_cast<uint16_t>(r.begin + margin); i + margin < r.end; ++i) {
    const float d = distance_to_line_m(points[i], a, b);
    if (d > best) {
      best = d;
      at = i;
    }
  }
  return best;
}

// The touch point is the mean of the points around the junction (a single point carries
// the full range noise, and it is often the very point that caused the split); the line it
// is measured against runs from the first piece's fitted start to the second's fitted end.
bool should_merge(const ScanPoints& points, const FittedLine& first, const FittedLine& second,
                  uint8_t junction_points, float threshold_m) {
  const Point2 a = first.start();
  const Point2 b = second.end();
  const uint16_t junction = second.points.begin;  // shared by both pieces after a split
  uint16_t lo = junction >= junction_points ? static_cast<uint16_t>(junction - junction_points) : 0;
  if (lo < first.points.begin) lo = first.points.begin;
  uint16_t hi = static_cast<uint16_t>(junction + junction_points + 1);
  if (hi > second.points.end) hi = second.points.end;
  Point2 touch;
  for (uint16_t i = lo; i < hi; ++i) {
    touch.x_m += points[i].x_m;
    touch.y_m += points[i].y_m;
  }
  touch.x_m /= static_cast<float>(hi - lo);
  touch.y_m /= static_cast<float>(hi - lo);
  return distance_to_line_m(touch, a, b) < threshold_m;
}

}  // namespace

SplitMergeStats split_and_merge(const ScanPoints& points, const Clusters& clusters,
                                const SlamParams& params, ScanLines& out) {
  SplitMergeStats stats;
  out.clear();
  for (const IndexRange& cluster : clusters) {
    const size_t cluster_first = out.size();
    // Split, depth first, left piece first: pieces come out in scan order.
    icam::FixedVector<IndexRange, kSplitStackDepth> stack;
    (void)stack.push_back(cluster);  // the stack is empty here
    while (!stack.empty() && !stats.full) {
      const IndexRange r = stack.back();
      stack.pop_back();
      if (r.size() >= 3) {
        uint16_t at = 0;
        const float d =
            farthest_point(points, r, params.chord_end_points, params.split_min_points, at);
        if (d > params.split_threshold_m && stack.size() + 2 <= stack.capacity()) {
          // The split point ends the left piece and starts the right one.
          (void)stack.push_back(IndexRange{at, r.end});
          (void)stack.push_back(IndexRange{r.begin, static_cast<uint16_t>(at + 1)});
          ++stats.splits;
          continue;
        }
        if (d > params.split_threshold_m) stats.stack_exhausted = true;  // kept unsplit
      }
      if (r.size() < 2) continue;
      if (!out.push_back(fit_line(points, r))) stats.full = true;
    }
    // Merge neighbours within this cluster until none qualifies.
    size_t i = cluster_first;
    while (i + 1 < out.size()) {
      if (should_merge(points, out[i], out[i + 1], params.chord_end_points,
                       params.merge_threshold_m)) {
        const IndexRange joined{out[i].points.begin, out[i + 1].points.end};
        out[i] = fit_line(points, joined);
        out.erase(i + 1);
        ++stats.merges;
        // The joined line may now merge with the one before it.
        if (i > cluster_first) --i;
      } else {
        ++i;
      }
    }
    if (stats.full) break;
  }
  stats.lines = static_cast<uint16_t>(out.size());
  return stats;
}

}  // namespace icam::slam
