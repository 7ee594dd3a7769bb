#include "rig/sim/latency_summary.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rig::sim {

nlohmann::json summarize_durations_ms(std::vector<double> durations_s) {
  nlohmann::json out = {{"samples", durations_s.size()}};
  if (durations_s.empty()) return out;
  std::sort(durations_s.begin(), durations_s.end());
  const auto rank = [&](double fraction) {
    // Nearest rank: the smallest sample with at least this fraction of samples at or below it.
    const auto n = static_cast<double>(durations_s.size());
    const auto k = static_cast<std::size_t>(std::max(1.0, std::ceil(fraction * n)));
    return durations_s[k - 1] * 1e3;
  };
  out["p50_ms"] = rank(0.50);
  out["p90_ms"] = rank(0.90);
  out["p99_ms"] = rank(0.99);
  out["max_ms"] = durations_s.back() * 1e3;
  out["mean_ms"] = std::accumulate(durations_s.begin(), durations_s.end(), 0.0) / static_cast<double>(durations_s.size()) * 1e3;
  return out;
}

std::vector<double> intervals(const std::vector<double>& times_s) {
  std::vector<double> out;
  for (std::size_t i = 1; i < times_s.size(); ++i) out.push_back(times_s[i] - times_s[i - 1]);
  return out;
}

std::vector<double> ages_since_latest(const std::vector<double>& causes_s, const std::vector<double>& events_s) {
  std::vector<double> out;
  for (const double t : events_s) {
    const auto after = std::upper_bound(causes_s.begin(), causes_s.end(), t);
    if (after == causes_s.begin()) continue;
    out.push_back(t - *(after - 1));
  }
  return out;
}

}  // namespace rig::sim
