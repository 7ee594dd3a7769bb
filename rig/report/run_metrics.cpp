#include "rig/report/run_metrics.h"

namespace rig::report {

const char* clock_name(ClockMode clock) {
  return clock == ClockMode::lockstep ? "lockstep" : "wall";
}

void set_map_metrics(RunMetrics& run, const MapMetrics& map) {
  run.map_mean_error_m = map.map_mean_error_m;
  run.map_max_error_m = map.map_max_error_m;
  run.map_precision = map.map_precision;
  run.wall_recall = map.wall_recall;
  run.double_lines = map.double_lines;
  run.map_lines = map.map_lines;
}

void set_path_metrics(RunMetrics& run, const PathMetrics& path) {
  run.heading_rms_deg = path.heading_rms_deg;
  run.heading_max_deg = path.heading_max_deg;
  run.ate_rms_m = path.ate_rms_m;
  run.final_position_error_m = path.final_position_error_m;
  run.loop_closure_error_m = path.loop_closure_error_m;
}

void set_times(RunMetrics& run, double sim_time_s, double wall_time_s) {
  run.sim_time_s = sim_time_s;
  run.wall_time_s = wall_time_s;
  run.real_time_factor = wall_time_s > 0.0 ? sim_time_s / wall_time_s : kNoValue;
}

std::vector<NamedMetric> metric_table(const RunMetrics& r) {
  using K = NamedMetric::Kind;
  auto i = [](std::int64_t v) { return static_cast<double>(v); };
  return {
      {"map_mean_error_m", K::real, r.map_mean_error_m},
      {"map_max_error_m", K::real, r.map_max_error_m},
      {"map_precision", K::real, r.map_precision},
      {"wall_recall", K::real, r.wall_recall},
      {"double_lines", K::integer, i(r.double_lines)},
      {"map_lines", K::integer, i(r.map_lines)},
      {"heading_rms_deg", K::real, r.heading_rms_deg},
      {"heading_max_deg", K::real, r.heading_max_deg},
      {"ate_rms_m", K::real, r.ate_rms_m},
      {"final_position_error_m", K::real, r.final_position_error_m},
      {"loop_closure_error_m", K::real, r.loop_closure_error_m},
      {"collisions", K::integer, i(r.collisions)},
      {"mission_complete", K::boolean, r.mission_complete ? 1.0 : 0.0},
      {"sim_time_s", K::real, r.sim_time_s},
      {"wall_time_s", K::real, r.wall_time_s},
      {"real_time_factor", K::real, r.real_time_factor},
      {"slam_steps", K::integer, i(r.slam_steps)},
      {"slam_step_us_max", K::real, r.slam_step_us_max},
      {"stop_timeouts", K::integer, i(r.stop_timeouts)},
      {"map_lines_seen_through", K::integer, i(r.map_lines_seen_through)},
  };
}

bool is_metric_name(std::string_view name) {
  for (const NamedMetric& m : metric_table(RunMetrics{}))
    if (name == m.name) return true;
  return false;
}

}  // namespace rig::report
