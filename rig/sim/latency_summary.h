// A set of measured durations summarised for report.json: how many, and the median, the
// 90th and 99th percentiles and the maximum in milliseconds (nearest-rank percentiles, so
// every figure is a sample that happened).
#pragma once
#include <vector>

#include <nlohmann/json.hpp>

namespace rig::sim {

// {"samples": n, "p50_ms", "p90_ms", "p99_ms", "max_ms", "mean_ms"}; only "samples" when empty.
nlohmann::json summarize_durations_ms(std::vector<double> durations_s);

// The intervals between consecutive times (ascending), e.g. frame arrivals: their spread is
// the jitter of the sender's period as the rig saw it.
std::vector<double> intervals(const std::vector<double>& times_s);

// For each event time, how long since the latest cause at or before it (causes ascending);
// events before the first cause are skipped. E.g. the time from the last byte of the newest
// scan the rig wrote to each pose the board sent back.
std::vector<double> ages_since_latest(const std::vector<double>& causes_s, const std::vector<double>& events_s);

}  // namespace rig::sim
