#include "rig/replay/replay_outputs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "rig/replay/gz_file.h"
#include "rig/replay/pose_interpolation.h"
#include "rig/report/atomic_file.h"
#include "rig/report/map_svg.h"

namespace rig::replay {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kDegPerRad = 180.0 / M_PI;
// Log errors listed in full in the report (the count is always complete).
constexpr std::size_t kListedErrors = 20;

Json opt(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

Json errors_json(const std::vector<LogError>& errors) {
  Json list = Json::array();
  for (std::size_t k = 0; k < errors.size() && k < kListedErrors; ++k) list.push_back(describe(errors[k]));
  return Json{{"count", errors.size()}, {"first", list}};
}

// A bin's edge for the report: seconds, or null for the open end.
Json edge(double s) { return std::isfinite(s) ? Json(s) : Json(nullptr); }

Json spans_json(const Score& s) {
  Json bins = Json::array();
  for (const SpanScore& b : s.by_span)
    bins.push_back(Json{{"min_span_s", edge(b.min_span_s)},
                        {"max_span_s", edge(b.max_span_s)},
                        {"relations_scored", b.covered},
                        {"trans_error_mean_m", opt(b.trans_error_mean_m)},
                        {"trans_error_median_m", opt(b.trans_error_median_m)},
                        {"rot_error_mean_deg", opt(b.rot_error_mean_deg)},
                        {"share_of_trans_error", b.share_of_trans_error}});
  return bins;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

}  // namespace

std::vector<Se2> align_to_first(const std::vector<Se2>& reference, const Se2& estimate_first) {
  std::vector<Se2> out;
  if (reference.empty()) return out;
  const Se2 to_est = compose(estimate_first, inverse(reference.front()));
  out.reserve(reference.size());
  for (const Se2& p : reference) out.push_back(compose(to_est, p));
  return out;
}

ReplayRun run_replay(const std::string& log_file, const std::optional<std::string>& relations_file,
                     const ReplayOptions& options, bool corrected_poses, const Replayer& replayer) {
  ReplayRun run;
  run.log_file = log_file;
  run.relations_file = relations_file;
  run.options = options;
  run.log = parse_carmen(read_maybe_gzipped(log_file));
  std::vector<Relation> relations;
  if (relations_file) {
    RelationsFile rf = parse_relations(read_maybe_gzipped(*relations_file));
    relations = rf.relations;
    run.relations = std::move(rf.relations);
    run.relation_errors = std::move(rf.errors);
  }
  run.through_wire = static_cast<bool>(replayer);
  run.result = replayer ? replayer(run.log, options, &run.wire) : replay_offline(run.log, options);
  if (!run.result.corrected) {
    for (ScanEstimate& e : run.result.estimates) e.corrected_pose = e.pose;
  }
  if (relations_file) {
    // The benchmark's convention: a SLAM system's final (corrected) trajectory is scored;
    // the poses as estimated at the time (what the board knew then) are scored too.
    auto timed = [&](bool corrected) {
      std::vector<TimedPose> poses;
      poses.reserve(run.result.estimates.size());
      for (const ScanEstimate& e : run.result.estimates) poses.push_back({e.t_s, corrected ? e.corrected_pose : e.pose});
      // Scan order is time order in a usable clock; sort anyway (the score needs it).
      std::sort(poses.begin(), poses.end(), [](const TimedPose& a, const TimedPose& b) { return a.t_s < b.t_s; });
      return poses;
    };
    const std::vector<TimedPose> poses = timed(false);
    run.score = score_relations(run.result.corrected ? timed(true) : poses, relations);
    if (run.result.corrected) run.score_online = score_relations(poses, relations);
    if (run.through_wire && !run.result.estimates.empty()) {
      std::vector<double> times;
      for (std::size_t i = run.result.start_scan; i < run.log.scans.size(); ++i)
        times.push_back(run.log.scans[i].ipc_timestamp_s);
      run.score_interpolated = score_relations(interpolate_poses(poses, times), relations);
    }
  }
  if (corrected_poses && !run.result.estimates.empty()) {
    std::vector<Se2> ref, est;
    for (const ScanEstimate& e : run.result.estimates) {
      const LogPose& p = run.log.scans[e.scan].pose;
      ref.push_back({p.x_m, p.y_m, p.theta_rad});
      est.push_back(e.pose);
    }
    run.reference = compare_to_reference(ref, est);
    run.reference_path = align_to_first(ref, est.front());
  }
  return run;
}

Json replay_report_json(const ReplayRun& run) {
  const ReplayResult& r = run.result;
  const ReplayOptions& o = run.options;
  Json metrics;
  const Score* s = run.score ? &*run.score : nullptr;
  metrics["trans_error_mean_m"] = s ? opt(s->trans_error_mean_m) : Json(nullptr);
  metrics["trans_error_std_m"] = s ? opt(s->trans_error_std_m) : Json(nullptr);
  metrics["rot_error_mean_deg"] = s ? opt(s->rot_error_mean_deg) : Json(nullptr);
  metrics["relations_covered"] = s ? Json(s->relations_covered) : Json(nullptr);
  metrics["trans_error_max_m"] = s ? opt(s->trans_error_max_m) : Json(nullptr);
  metrics["trans_error_median_m"] = s ? opt(s->trans_error_median_m) : Json(nullptr);
  metrics["rot_error_std_deg"] = s ? opt(s->rot_error_std_deg) : Json(nullptr);
  metrics["relations"] = s ? Json(s->relations) : Json(nullptr);
  metrics["relations_scored"] = s ? Json(s->covered) : Json(nullptr);
  metrics["by_span"] = s ? spans_json(*s) : Json(nullptr);
  metrics["scored_trajectory"] = run.result.corrected ? "corrected: the final keyframe chain after loop closing" : "online: each pose as estimated at its scan";
  if (run.score_online) {
    const Score& so = *run.score_online;
    metrics["online"] = Json{{"what", "each pose as estimated at its scan (before later loop closures)"},
                             {"trans_error_mean_m", opt(so.trans_error_mean_m)},
                             {"trans_error_std_m", opt(so.trans_error_std_m)},
                             {"trans_error_median_m", opt(so.trans_error_median_m)},
                             {"trans_error_max_m", opt(so.trans_error_max_m)},
                             {"rot_error_mean_deg", opt(so.rot_error_mean_deg)}};
  }
  metrics["loops_closed"] = r.loops_closed;
  metrics["backcorrections"] = r.backcorrections;
  metrics["lines_backcorrected"] = r.lines_backcorrected;
  metrics["keyframes"] = r.keyframes;
  metrics["keyframes_thinned"] = r.keyframes_thinned;
  if (run.score_interpolated) {
    const Score& si = *run.score_interpolated;
    metrics["interpolated"] = Json{{"what", "the board's poses interpolated at every logged scan's time"},
                                   {"trans_error_mean_m", opt(si.trans_error_mean_m)},
                                   {"trans_error_std_m", opt(si.trans_error_std_m)},
                                   {"trans_error_median_m", opt(si.trans_error_median_m)},
                                   {"rot_error_mean_deg", opt(si.rot_error_mean_deg)},
                                   {"relations_covered", si.relations_covered}};
  }
  metrics["scans"] = r.scans;
  metrics["slam_steps"] = r.slam_steps;
  metrics["map_lines"] = r.map.size();
  metrics["map_updates"] = r.map_updates;
  metrics["heading_valid_share"] = r.slam_steps ? static_cast<double>(r.heading_valid) / static_cast<double>(r.slam_steps) : 0.0;
  metrics["x_constrained_share"] = r.slam_steps ? static_cast<double>(r.x_constrained) / static_cast<double>(r.slam_steps) : 0.0;
  metrics["y_constrained_share"] = r.slam_steps ? static_cast<double>(r.y_constrained) / static_cast<double>(r.slam_steps) : 0.0;
  std::vector<Se2> est;
  for (const ScanEstimate& e : r.estimates) est.push_back(e.pose);
  metrics["estimated_path_length_m"] = path_length_m(est);
  metrics["run_time_s"] = r.run_time_s;
  metrics["slam_step_us_max"] = r.step_us_max;
  if (run.through_wire) {
    // Not seen from outside the board: its telemetry carries the pose, not these.
    metrics["x_constrained_share"] = nullptr;
    metrics["y_constrained_share"] = nullptr;
    metrics["slam_step_us_max"] = nullptr;
  }
  if (run.reference) {
    const ReferenceComparison& c = *run.reference;
    metrics["reference_run_length_m"] = c.run.reference_length_m;
    metrics["mapped_run_length_m"] = c.mapped_length_m;
    metrics["run_length_ratio"] = c.length_ratio;
    metrics["reference_path_length_m"] = c.reference_path_length_m;
  }

  Json j;
  j["log"] = run.log_file;
  j["relations"] = run.relations_file ? Json(*run.relations_file) : Json(nullptr);
  j["mode"] = run.through_wire ? "through-wire" : "offline";
  j["odometry"] = o.use_odometry;
  j["odometry_position_prior"] = o.use_odometry && o.odometry_position_prior;
  j["started"] = r.started;
  j["metrics"] = metrics;
  if (run.reference) {
    const ReferenceComparison& c = *run.reference;
    j["reference_run"] = Json{{"first_scan", r.estimates.at(c.run.first).scan},
                              {"last_scan", r.estimates.at(c.run.last).scan},
                              {"reference_length_m", c.run.reference_length_m},
                              {"mapped_length_m", c.mapped_length_m}};
  }
  if (run.through_wire) j["wire"] = run.wire;
  j["counters"] = Json{{"start_scan", r.start_scan},
                       {"initial_yaw_deg", r.initial_yaw_rad * kDegPerRad},
                       {"heading_valid", r.heading_valid},
                       {"x_constrained", r.x_constrained},
                       {"y_constrained", r.y_constrained},
                       {"scan_odometry_x", r.scan_odometry_x},
                       {"scan_odometry_y", r.scan_odometry_y},
                       {"scan_odometry_coasted_x", r.scan_odometry_coasted_x},
                       {"scan_odometry_coasted_y", r.scan_odometry_coasted_y},
                       {"scan_icp_keyframes", r.scan_icp_keyframes},
                       {"scan_icp_too_few_matches", r.scan_icp_too_few_matches},
                       {"scan_icp_beyond_bound", r.scan_icp_beyond_bound},
                       {"scratch_full_steps", r.scratch_full},
                       {"map_full", r.map_full},
                       {"lines_dropped_full", r.lines_dropped_full},
                       {"beams", r.beams},
                       {"beams_no_return", r.beams_no_return},
                       {"scans_truncated", r.scans_truncated}};
  if (run.through_wire) {
    // Inside the board: not on its telemetry. heading_valid counts poses of quality > 0
    // (a valid heading while the laser is healthy).
    for (const char* k : {"x_constrained", "y_constrained", "scratch_full_steps", "map_full", "lines_dropped_full",
                          "beams_no_return", "scans_truncated"})
      j["counters"][k] = nullptr;
  }
  j["clock"] = r.nominal_clock ? Json{{"source", "nominal"}, {"scan_period_s", r.scan_period_s}}
                               : Json{{"source", "log ipc_timestamp"}};
  const CarmenLog& log = run.log;
  j["log_read"] = Json{{"lines", log.lines},
                       {"scans", log.scans.size()},
                       {"odometry", log.odometry.size()},
                       {"comments", log.comments},
                       {"other_messages", log.other_messages},
                       {"errors", errors_json(log.errors)}};
  if (run.relations_file) j["relations_read"] = Json{{"errors", errors_json(run.relation_errors)}};
  j["options"] = Json{{"beam_spacing", o.spacing == BeamSpacing::kFullSpan ? "180/(n-1)" : "180/n"},
                      {"no_return_m", o.no_return_m},
                      {"min_range_m", o.min_range_m},
                      {"map_period_s", o.map_period_s},
                      {"max_range_used_m", o.slam.max_range_used_m},
                      {"max_speed_mps", o.slam.max_speed_mps},
                      {"match_margin_m", o.slam.match_margin_m},
                      {"max_search_m", o.slam.max_search_m},
                      {"min_support_m", o.slam.min_support_m},
                      {"min_support_unambiguous_m", o.slam.min_support_unambiguous_m},
                      {"line_min_length_m", o.slam.line_min_length_m},
                      {"line_min_points", o.slam.line_min_points},
                      {"map_merge_gap_m", o.slam.map_merge_gap_m},
                      {"map_merge_offset_m", o.slam.map_merge_offset_m},
                      {"prediction", o.slam.prediction == icam::slam::Prediction::kZeroMotion ? "zero motion" : "constant velocity"},
                      {"heading_rate_gain", o.use_odometry ? 0.0 : o.heading_rate_gain},
                      {"heading_rate_horizon_s", o.heading_rate_horizon_s},
                      {"track_rotation", o.track_rotation && !o.use_odometry},
                      {"scan_odometry", o.scan_odometry && !o.use_odometry},
                      {"scan_odometry_min_quality", o.scan_translation.min_quality},
                      {"scan_odometry_coast_s", o.scan_translation.coast_s},
                      {"scan_odometry_collinear_ratio", o.scan_translation.collinear_ratio},
                      {"scan_icp_heading", o.scan_icp_heading && o.scan_odometry && !o.use_odometry &&
                                               o.scan_odometry_method == ReplayOptions::ScanOdometryMethod::kIcp},
                      {"scan_icp_heading_gain", o.scan_icp_heading_gain},
                      {"scan_odometry_method", o.scan_odometry_method == ReplayOptions::ScanOdometryMethod::kIcp ? "icp" : "histogram"},
                      {"odometry_heading_as_motion", o.use_odometry && o.odometry_heading_as_motion},
                      {"heading_rate_decay", o.heading_rate_decay},
                      {"heading_min_quality", o.heading.min_quality},
                      {"heading_max_yaw_change_deg", o.heading.max_yaw_change_rad * kDegPerRad},
                      {"heading_track_window_deg", o.heading.track_window_rad * kDegPerRad}};
  return j;
}

void write_replay_outputs(const std::filesystem::path& folder, const ReplayRun& run) {
  std::filesystem::create_directories(folder);
  const ReplayResult& r = run.result;
  rig::report::write_file_atomically(folder / "report.json", replay_report_json(run).dump(2) + "\n");

  rig::report::MapSvgInput in;
  int id = 0;
  for (const icam::slam::MapLine& m : r.map) {
    rig::report::PlacedLine l;
    l.id = ++id;
    if (m.axis == icam::slam::Axis::kX) {
      l.board_axis = rig::report::Axis::x;
      l.world = {{m.from_m, m.offset_m}, {m.to_m, m.offset_m}};
    } else {
      l.board_axis = rig::report::Axis::y;
      l.world = {{m.offset_m, m.from_m}, {m.offset_m, m.to_m}};
    }
    in.map.push_back(l);
  }
  const double t0 = r.estimates.empty() ? 0.0 : r.estimates.front().t_s;
  for (const ScanEstimate& e : r.estimates)
    in.estimated_path.push_back({e.t_s - t0, e.pose.x_m, e.pose.y_m, e.pose.yaw_rad});
  for (std::size_t k = 0; k < run.reference_path.size(); ++k) {
    const Se2& p = run.reference_path[k];
    in.true_path.push_back({static_cast<double>(k), p.x_m, p.y_m, p.yaw_rad});
  }
  if (!r.estimates.empty()) {
    const Se2& p = r.estimates.front().pose;
    in.start = {p.x_m, p.y_m, p.yaw_rad};
  }
  rig::report::MapSvgOptions svg;
  svg.pixels_per_m = 20.0;
  svg.title = std::string(run.through_wire ? "replay through the wire " : "replay ") +
              std::filesystem::path(run.log_file).filename().string() +
              (!run.options.use_odometry                 ? " (no odometry)"
               : run.options.odometry_position_prior ? " (odometry prior)"
                                                     : " (odometry heading prior)");
  if (run.score_interpolated && run.score_interpolated->trans_error_mean_m)
    svg.caption.push_back("interpolated at every scan: trans " + num(*run.score_interpolated->trans_error_mean_m) +
                          " m, covered " + num(run.score_interpolated->relations_covered));
  if (run.score && run.score->trans_error_mean_m)
    svg.caption.push_back("relations: trans " + num(*run.score->trans_error_mean_m) + " +- " +
                          num(*run.score->trans_error_std_m) + " m, rot " +
                          num(*run.score->rot_error_mean_deg) + " deg, covered " +
                          num(run.score->relations_covered));
  if (run.reference)
    svg.caption.push_back("straight run: mapped " + num(run.reference->mapped_length_m) + " m of " +
                          num(run.reference->run.reference_length_m) + " m");
  svg.caption.push_back(std::to_string(r.map.size()) + " map lines, " + std::to_string(r.slam_steps) +
                        " steps");
  rig::report::write_map_svg(folder / "map.svg", in, svg);

  std::ostringstream csv;
  csv << "scan,t_s,x_m,y_m,yaw_rad,heading_valid,x_constrained,y_constrained,map_updated,corrected_x_m,corrected_y_m\n";
  char line[256];
  for (const ScanEstimate& e : r.estimates) {
    std::snprintf(line, sizeof line, "%zu,%.6f,%.4f,%.4f,%.5f,%d,%d,%d,%d,%.4f,%.4f\n", e.scan, e.t_s, e.pose.x_m,
                  e.pose.y_m, e.pose.yaw_rad, e.heading_valid, e.x_constrained, e.y_constrained,
                  e.map_updated, e.corrected_pose.x_m, e.corrected_pose.y_m);
    csv << line;
  }
  rig::report::write_file_atomically(folder / "path.csv", csv.str());

  if (!run.score) return;
  // Each scored relation's error (the scored trajectory's), to find where a run goes wrong.
  std::ostringstream rel;
  rel << "relation,t1_s,t2_s,span_s,trans_error_m,rot_error_deg\n";
  for (const RelationError& e : run.score->errors) {
    const Relation& q = run.relations.at(e.relation);
    std::snprintf(line, sizeof line, "%zu,%.6f,%.6f,%.3f,%.4f,%.4f\n", e.relation, q.t1_s, q.t2_s, e.span_s, e.trans_m,
                  e.rot_rad * kDegPerRad);
    rel << line;
  }
  rig::report::write_file_atomically(folder / "relations.csv", rel.str());
}

}  // namespace rig::replay
