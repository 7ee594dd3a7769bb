// Step 7: the global map of orthogonal lines, its update and its optimisation, and the
// change journal telemetry needs to send exactly what changed.
// Update: a new line (already placed in the world by the estimated pose) merges into the
// nearest parallel map line whose offset differs by less than map_merge_offset_m and whose
// extent is less than map_merge_gap_m away: the extents unite and the offset becomes the
// point-count-weighted mean (a wall seen a hundred times is not moved by one noisy scan).
// Otherwise it is added. Optimisation: lines that now satisfy the same test merge, so the
// map holds no double lines. Capacity is fixed (kMaxMapLines); a line that does not fit is
// counted and dropped, the map stays as it was.
#pragma once
#include <stdint.h>

#include "protocol/common/fixed_vector.h"
#include "target/slam/map_line.h"
#include "target/slam/slam_params.h"

namespace icam::slam {

// What one map update changed. An id added and removed within the same update appears in
// neither list; an added id is not also listed as updated. overflow: a list was full, so
// the receiver should ask for the whole map.
struct MapJournal {
  icam::FixedVector<uint16_t, kMaxJournalIds> added;
  icam::FixedVector<uint16_t, kMaxJournalIds> updated;
  icam::FixedVector<uint16_t, kMaxJournalIds> removed;
  bool overflow = false;
  void clear();
};

enum class Integration : uint8_t { kMerged, kAdded, kDroppedFull, kDroppedInvalid };

class LineMap {
 public:
  void clear();
  // Starts a map update: clears the journal.
  void begin_update();
  // line.id is ignored (the map assigns ids). extent_known false: the position along the
  // line is only predicted (that axis went unmeasured), so a merge takes the line's offset
  // but leaves the map line's extent as it is (a drifting prediction must not stretch
  // walls that were mapped well).
  Integration integrate(const MapLine& line, const SlamParams& params, bool extent_known = true);
  // Moves line i (a loop closure's back-correction): its offset and its extent by these
  // amounts; the line is marked changed (journal, and optimise() merges it with any line
  // it now matches). Call between begin_update() and optimise().
  void shift(uint16_t i, float offset_m, float along_m);
  // Merges map lines changed in this update with any line they now match; returns merges.
  uint16_t optimise(const SlamParams& params);
  // Removes line i (see_through.h: a line the scan sees through); noted in the journal.
  // Call between begin_update() and optimise().
  void remove(uint16_t i);

  uint16_t size() const { return static_cast<uint16_t>(lines_.size()); }
  const MapLine& operator[](uint16_t i) const { return lines_[i]; }
  const MapLine* data() const { return lines_.data(); }
  const MapLine* begin() const { return lines_.begin(); }
  const MapLine* end() const { return lines_.end(); }
  // The line with this id, or nullptr.
  const MapLine* find(uint16_t id) const;
  bool full() const { return lines_.full(); }
  // Lines refused because the map was full, since clear().
  uint32_t dropped_full() const { return dropped_full_; }
  const MapJournal& journal() const { return journal_; }

 private:
  static bool mergeable(const MapLine& a, const MapLine& b, const SlamParams& params);
  static void absorb(MapLine& into, const MapLine& other, const SlamParams& params, bool extend = true);
  uint16_t allocate_id();
  void note_updated(uint16_t id);
  void note_removed(uint16_t id);
  void remove_at(uint16_t i);

  icam::FixedVector<MapLine, kMaxMapLines> lines_;
  bool dirty_[kMaxMapLines] = {};  // changed in this update, to be checked by optimise()
  MapJournal journal_;
  uint16_t next_id_ = 1;
  uint32_t dropped_full_ = 0;
};

}  // namespace icam::slam
