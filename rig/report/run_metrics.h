// Everything report.json says about one run, as one struct the run fills in as it goes.
//
// The metric names are the contract with whoever reads report.json (CI scripts, the scenario
// criteria), so they exist in exactly one place: metric_table() below. The JSON writer and
// the criteria both read the metrics through it, and a test checks the names.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "rig/report/map_metrics.h"
#include "rig/report/path_metrics.h"

namespace rig::report {

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

enum class ClockMode { lockstep, wall };

const char* clock_name(ClockMode clock);

// Byte and frame counters of one wire (SCIP, quad link, telemetry, ...), seen from the rig.
struct WireStats {
  std::string name;
  std::uint64_t bytes_rig_to_board = 0;
  std::uint64_t bytes_board_to_rig = 0;
  std::uint64_t frames_good = 0;  // frames or replies that parsed and checked
  std::uint64_t checksum_errors = 0;
  std::uint64_t resyncs = 0;
};

// Real-valued metrics start as kNoValue (NaN): a metric the run never measured is written as
// null and fails any criterion on it, rather than passing as a convenient 0.
struct RunMetrics {
  double map_mean_error_m = kNoValue;
  double map_max_error_m = kNoValue;
  double map_precision = kNoValue;
  double wall_recall = kNoValue;
  std::int64_t double_lines = 0;
  std::int64_t map_lines = 0;
  double heading_rms_deg = kNoValue;
  double heading_max_deg = kNoValue;
  double ate_rms_m = kNoValue;
  double final_position_error_m = kNoValue;
  double loop_closure_error_m = kNoValue;
  std::int64_t collisions = 0;
  bool mission_complete = false;
  double sim_time_s = kNoValue;
  double wall_time_s = kNoValue;
  double real_time_factor = kNoValue;  // sim_time_s / wall_time_s
  std::int64_t slam_steps = 0;
  double slam_step_us_max = kNoValue;
  // From the SLAM board's last FaultCounters telemetry (it forwards the nav board's): stops
  // before a turn that never settled, and map lines the see-through check removed.
  std::int64_t stop_timeouts = 0;
  std::int64_t map_lines_seen_through = 0;
};

void set_map_metrics(RunMetrics& run, const MapMetrics& map);
void set_path_metrics(RunMetrics& run, const PathMetrics& path);
// Sets both times and the real-time factor derived from them (NaN when wall time is 0).
void set_times(RunMetrics& run, double sim_time_s, double wall_time_s);

struct NamedMetric {
  enum class Kind { real, integer, boolean };
  const char* name;
  Kind kind;
  double value;  // NaN: no value; booleans are 0 or 1
};

// The metrics in report.json's order, by the names report.json uses.
std::vector<NamedMetric> metric_table(const RunMetrics& run);

// True for a name in metric_table(); lets a scenario loader reject a typo before the run.
bool is_metric_name(std::string_view name);

}  // namespace rig::report
