// What `benchrig replay` leaves in its folder:
//   report.json  the score (metrics.trans_error_mean_m, trans_error_std_m, rot_error_mean_deg,
//                relations_covered, ...), the run's counters, the log's errors and the options
//   map.svg      the final map lines (black) and the estimated path (dashed), drawn by
//                rig/report's map.svg writer; no floor plan (real buildings have none here);
//                the reference path, when the log carries one, as the "true path"
//   path.csv     the estimated pose of every scan (t_s, x_m, y_m, yaw_rad, flags)
//   relations.csv with relations: each scored relation's span and errors
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rig/replay/carmen_log.h"
#include "rig/replay/kuemmerle_score.h"
#include "rig/replay/reference_path.h"
#include "rig/replay/relations.h"
#include "rig/replay/replay.h"

namespace rig::replay {

struct ReplayRun {
  std::string log_file;
  std::optional<std::string> relations_file;
  ReplayOptions options;
  CarmenLog log;
  ReplayResult result;
  std::optional<Score> score;                     // with relations
  // --through-wire: the board's poses interpolated at every logged scan's time in the run.
  std::optional<Score> score_interpolated;
  // With loop closing (offline): the poses as estimated at the time; `score` is the corrected trajectory's.
  std::optional<Score> score_online;
  std::vector<Relation> relations;                // as read (Score::errors index them)
  std::vector<LogError> relation_errors;
  std::optional<ReferenceComparison> reference;   // with corrected poses
  std::vector<Se2> reference_path;                // in the estimate's frame (for the figure)
  // --through-wire: the byte path's figures (through_wire.h); empty object offline.
  nlohmann::ordered_json wire = nlohmann::ordered_json::object();
  bool through_wire = false;
};

// What replays the log: offline (replay_offline) unless a caller hands in another (the
// through-wire replay lives in its own library). It may fill the wire figures.
using Replayer = std::function<ReplayResult(const CarmenLog&, const ReplayOptions&, nlohmann::ordered_json* wire)>;

nlohmann::ordered_json replay_report_json(const ReplayRun& run);

// Reads the log (and the relations), replays it, scores it. With corrected_poses the FLASER's
// x y theta are taken as the reference path. Throws LogReadError when a file cannot be read.
ReplayRun run_replay(const std::string& log_file, const std::optional<std::string>& relations_file,
                     const ReplayOptions& options, bool corrected_poses, const Replayer& replayer = {});

// Writes report.json, map.svg, path.csv (and relations.csv) into folder (created if missing).
void write_replay_outputs(const std::filesystem::path& folder, const ReplayRun& run);

// The reference poses moved into the estimate's frame so their first poses coincide.
std::vector<Se2> align_to_first(const std::vector<Se2>& reference, const Se2& estimate_first);

}  // namespace rig::replay
