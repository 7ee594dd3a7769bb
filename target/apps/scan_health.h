// Is the laser telling the truth? The SCIP client checks each block's form; this checks
// what a well-formed stream can still get wrong, so the SLAM board stops giving the nav board
// a valid pose (the nav board then hovers: protocol/boardlink "Pose time-out") instead of
// steering on a picture that is not the world's:
//   - frozen ranges: a scan bit-identical to the one before. A real sensor never repeats
//     exactly (its noise alone changes some of 271 values), so a copy is a sensor or a
//     buffer that stopped, even with fresh stamps. A copy is never used (it adds nothing
//     and would pin the pose where the vehicle was); frozen_scans copies in a row are a fault.
//   - stamps that do not advance: the client drops such scans (scans_dropped_repeated_stamp);
//     any since the previous scan is a fault, and the scans it still accepts in between (the
//     first after each stream restart) do not end it.
// A fault ends after recover_scans good scans in a row (changing ranges, no stamp dropped).
#pragma once
#include <stdint.h>

namespace icam::apps {

struct ScanHealthParams {
  uint8_t frozen_scans = 2;   // scans, range [1, 50]: copies in a row that are a fault
  uint8_t recover_scans = 3;  // scans, range [1, 50]: good scans in a row that end it (0.6 s at 5 Hz)
};

struct ScanHealthCounters {
  uint32_t frozen_scans = 0;      // scans identical to the one before (never used)
  uint32_t frozen_faults = 0;     // faults begun by frozen ranges
  uint32_t stamp_faults = 0;      // faults begun by stamps that did not advance
  uint32_t recoveries = 0;        // faults ended by good scans
};

class ScanHealth {
 public:
  explicit ScanHealth(const ScanHealthParams& params = {}) : params_(params) {}

  // One scan the client published, with the client's running count of scans it dropped for
  // a repeated stamp. Returns whether the scan may be used (false: a copy of the previous).
  bool on_scan(const uint16_t* ranges_mm, uint16_t count, uint32_t repeated_stamp_drops);

  // No fault now: the pose from these scans may be given as valid.
  bool healthy() const { return !faulted_; }
  const ScanHealthCounters& counters() const { return counters_; }

  // FNV-1a (32 bit) of the ranges: equal scans, equal hashes; a different scan has the same
  // hash with odds of 2^-32, far below a scan's other failure modes, and it costs 4 bytes
  // of RAM where a copy of the previous scan would cost 2 kB.
  static uint32_t hash(const uint16_t* ranges_mm, uint16_t count);

 private:
  ScanHealthParams params_;
  ScanHealthCounters counters_;
  bool have_previous_ = false;
  uint32_t previous_hash_ = 0;
  uint16_t previous_count_ = 0;
  uint32_t last_drops_ = 0;
  uint8_t copies_in_a_row_ = 0;
  uint8_t good_in_a_row_ = 0;
  bool faulted_ = false;
};

}  // namespace icam::apps
