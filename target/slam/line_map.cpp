#include "target/slam/line_map.h"

#include <math.h>

namespace icam::slam {
namespace {

constexpr uint16_t kMaxPoints = 0xFFFF;

bool contains(const icam::FixedVector<uint16_t, kMaxJournalIds>& list, uint16_t id) {
  for (uint16_t v : list) {
    if (v == id) return true;
  }
  return false;
}

bool erase_value(icam::FixedVector<uint16_t, kMaxJournalIds>& list, uint16_t id) {
  for (size_t i = 0; i < list.size(); ++i) {
    if (list[i] == id) {
      list.erase(i);
      return true;
    }
  }
  return false;
}

}  // namespace

void MapJournal::clear() {
  added.clear();
  updated.clear();
  removed.clear();
  overflow = false;
}

void LineMap::clear() {
  lines_.clear();
  for (bool& d : dirty_) d = false;
  journal_.clear();
  next_id_ = 1;
  dropped_full_ = 0;
}

void LineMap::begin_update() {
  journal_.clear();
  for (bool& d : dirty_) d = false;
}

const MapLine* LineMap::find(uint16_t id) const {
  for (const MapLine& l : lines_) {
    if (l.id == id) return &l;
  }
  return nullptr;
}

bool LineMap::mergeable(const MapLine& a, const MapLine& b, const SlamParams& params) {
  if (a.axis != b.axis) return false;
  if (!(fabsf(a.offset_m - b.offset_m) < params.map_merge_offset_m)) return false;
  const float gap = (a.from_m > b.from_m ? a.from_m : b.from_m) - (a.to_m < b.to_m ? a.to_m : b.to_m);
  return gap < params.map_merge_gap_m;
}

namespace {

// The wall-end flag of one end after a merge: the end that reaches farther decides; ends
// within end_merge_m of each other are the same end, real if either saw it as real.
// (The extent itself still takes the farther one, within end_merge_m too.)
// `outward` is -1 for from (smaller is farther), +1 for to.
uint8_t merged_end(float into_m, bool into_end, float other_m, bool other_end, float outward,
                   bool extend, float same_m, uint8_t flag) {
  // Without a known extent the other line's ends are only predicted: they change nothing.
  if (!extend) return into_end ? flag : 0;
  const float beyond_m = (other_m - into_m) * outward;  // > 0: other reaches farther
  bool real = into_end;
  if (fabsf(beyond_m) <= same_m) {
    real = into_end || other_end;
  } else if (beyond_m > 0.0f) {
    real = other_end;  // the wall goes on past the old end
  }
  return real ? flag : 0;
}

}  // namespace

void LineMap::absorb(MapLine& into, const MapLine& other, const SlamParams& params, bool extend) {
  const float wa = static_cast<float>(into.points > 0 ? into.points : 1);
  const float wb = static_cast<float>(other.points > 0 ? other.points : 1);
  into.offset_m = (into.offset_m * wa + other.offset_m * wb) / (wa + wb);
  const uint8_t ends = static_cast<uint8_t>(
      merged_end(into.from_m, (into.wall_ends & kFromIsWallEnd) != 0, other.from_m,
                 (other.wall_ends & kFromIsWallEnd) != 0, -1.0f, extend, params.end_merge_m,
                 kFromIsWallEnd) |
      merged_end(into.to_m, (into.wall_ends & kToIsWallEnd) != 0, other.to_m,
                 (other.wall_ends & kToIsWallEnd) != 0, 1.0f, extend, params.end_merge_m,
                 kToIsWallEnd));
  into.wall_ends = ends;
  // The merged line keeps the older keyframe (16-bit seqs compared modulo 2^16): it now
  // agrees with the older part of the map, which a later back-correction must not move.
  if (static_cast<int16_t>(static_cast<uint16_t>(other.keyframe - into.keyframe)) < 0) into.keyframe = other.keyframe;
  if (extend && other.from_m < into.from_m) into.from_m = other.from_m;
  if (extend && other.to_m > into.to_m) into.to_m = other.to_m;
  const uint32_t sum = static_cast<uint32_t>(into.points) + other.points;
  into.points = static_cast<uint16_t>(sum > kMaxPoints ? kMaxPoints : sum);
}

uint16_t LineMap::allocate_id() {
  // Ids increase and wrap; after a wrap, skip ids still in use (0 is never used).
  for (;;) {
    const uint16_t id = next_id_;
    next_id_ = static_cast<uint16_t>(next_id_ + 1);
    if (next_id_ == 0) next_id_ = 1;
    if (find(id) == nullptr) return id;
  }
}

void LineMap::note_updated(uint16_t id) {
  if (contains(journal_.added, id) || contains(journal_.updated, id)) return;
  if (!journal_.updated.push_back(id)) journal_.overflow = true;
}

void LineMap::note_removed(uint16_t id) {
  erase_value(journal_.updated, id);
  if (erase_value(journal_.added, id)) return;  // never reached the receiver
  if (!journal_.removed.push_back(id)) journal_.overflow = true;
}

void LineMap::remove_at(uint16_t i) {
  const uint16_t last = static_cast<uint16_t>(lines_.size() - 1);
  dirty_[i] = dirty_[last];
  dirty_[last] = false;
  lines_.swap_remove(i);
}

Integration LineMap::integrate(const MapLine& line, const SlamParams& params, bool extent_known) {
  if (!(line.to_m >= line.from_m) || !isfinite(line.offset_m) || !isfinite(line.from_m) ||
      !isfinite(line.to_m)) {
    return Integration::kDroppedInvalid;
  }
  // The nearest mergeable line (smallest offset difference).
  int32_t best = -1;
  float best_diff = INFINITY;
  for (uint16_t i = 0; i < lines_.size(); ++i) {
    if (!mergeable(lines_[i], line, params)) continue;
    const float diff = fabsf(lines_[i].offset_m - line.offset_m);
    if (diff < best_diff) {
      best_diff = diff;
      best = i;
    }
  }
  if (best >= 0) {
    MapLine& m = lines_[static_cast<uint16_t>(best)];
    absorb(m, line, params, extent_known);
    dirty_[best] = true;
    note_updated(m.id);
    return Integration::kMerged;
  }
  if (lines_.full()) {
    ++dropped_full_;
    return Integration::kDroppedFull;
  }
  MapLine added = line;
  added.id = allocate_id();
  (void)lines_.push_back(added);  // not full: checked above
  dirty_[lines_.size() - 1] = true;
  if (!journal_.added.push_back(added.id)) journal_.overflow = true;
  return Integration::kAdded;
}

void LineMap::shift(uint16_t i, float offset_m, float along_m) {
  if (i >= lines_.size()) return;
  MapLine& m = lines_[i];
  m.offset_m += offset_m;
  m.from_m += along_m;
  m.to_m += along_m;
  dirty_[i] = true;
  note_updated(m.id);
}

uint16_t LineMap::optimise(const SlamParams& params) {
  uint16_t merges = 0;
  for (;;) {
    uint16_t i = 0;
    while (i < lines_.size() && !dirty_[i]) ++i;
    if (i == lines_.size()) break;
    dirty_[i] = false;
    for (uint16_t j = 0; j < lines_.size(); ++j) {
      if (j == i || !mergeable(lines_[i], lines_[j], params)) continue;
      // The line with more points survives (keeps its id); the other is removed.
      const uint16_t keep = lines_[i].points >= lines_[j].points ? i : j;
      const uint16_t drop = keep == i ? j : i;
      absorb(lines_[keep], lines_[drop], params);
      dirty_[keep] = true;
      note_updated(lines_[keep].id);
      note_removed(lines_[drop].id);
      remove_at(drop);
      ++merges;
      break;  // indices moved; look for the next dirty line afresh
    }
  }
  return merges;
}

void LineMap::remove(uint16_t i) {
  if (i >= lines_.size()) return;
  note_removed(lines_[i].id);
  remove_at(i);
}

}  // namespace icam::slam
