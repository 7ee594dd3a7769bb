#include "target/apps/scan_health.h"

namespace icam::apps {

namespace {
constexpr uint32_t kFnvOffset = 2166136261u;  // FNV-1a 32-bit parameters (Fowler, Noll, Vo)
constexpr uint32_t kFnvPrime = 16777619u;
constexpr uint32_t kByteMask = 0xFFu;
constexpr uint32_t kBitsPerByte = 8;
}  // namespace

uint32_t ScanHealth::hash(const uint16_t* ranges_mm, uint16_t count) {
  uint32_t h = kFnvOffset;
  for (uint16_t i = 0; i < count; ++i) {
    h = (h ^ (ranges_mm[i] & kByteMask)) * kFnvPrime;
    h = (h ^ (static_cast<uint32_t>(ranges_mm[i]) >> kBitsPerByte)) * kFnvPrime;
  }
  return h;
}

bool ScanHealth::on_scan(const uint16_t* ranges_mm, uint16_t count, uint32_t repeated_stamp_drops) {
  const uint32_t h = hash(ranges_mm, count);
  const bool copy = have_previous_ && count == previous_count_ && h == previous_hash_;
  const bool stamps_stuck = have_previous_ && repeated_stamp_drops != last_drops_;
  have_previous_ = true;
  previous_hash_ = h;
  previous_count_ = count;
  last_drops_ = repeated_stamp_drops;

  if (copy) {
    ++counters_.frozen_scans;
    if (copies_in_a_row_ < UINT8_MAX) ++copies_in_a_row_;
  } else {
    copies_in_a_row_ = 0;
  }
  const bool frozen = copies_in_a_row_ >= params_.frozen_scans;
  if (!faulted_ && (frozen || stamps_stuck)) {
    faulted_ = true;
    good_in_a_row_ = 0;
    if (stamps_stuck) ++counters_.stamp_faults;
    else ++counters_.frozen_faults;
  } else if (faulted_) {
    if (copy || stamps_stuck) {
      good_in_a_row_ = 0;
    } else if (++good_in_a_row_ >= params_.recover_scans) {
      faulted_ = false;
      ++counters_.recoveries;
    }
  }
  return !copy;
}

}  // namespace icam::apps
