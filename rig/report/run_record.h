// What a run hands the report, and scoring it in one call.
//
// The sim/CLI collects these numbers during a run (the ground station's map and pose
// messages, the physics' true pose, the SLAM's scan times) and calls score_run() at the end,
// or every few seconds to keep report.json current. Everything the board produced is in the
// board's frame; `start` places it. A caller that already has world coordinates passes the
// identity start pose (the default).
#pragma once

#include <string>
#include <vector>

#include "rig/report/map_metrics.h"
#include "rig/report/path_metrics.h"
#include "rig/report/run_metrics.h"
#include "rig/report/types.h"

namespace rig::report {

struct RunRecord {
  FloorPlan plan;                          // the true floor plan, world frame
  Pose2 start;                             // fixes the board's frame in the world
  std::vector<MapLine> board_lines;        // the board's final map, board frame
  std::vector<PathSample> true_path;       // world frame, >= 50 Hz
  std::vector<PathSample> board_estimate;  // the board's pose estimates, board frame, 5 Hz
  std::vector<ScanPosition> scans;         // true positions of the scans the SLAM used
};

struct ScoringOptions {
  MapMetricsOptions map;
  PathMetricsOptions path;
};

struct ScoredRun {
  std::vector<PlacedLine> map;       // board_lines placed in the world
  std::vector<PathSample> estimate;  // board_estimate placed in the world
  MapMetrics map_metrics;
  PathMetrics path_metrics;
  // Why the map or the path could not be scored (the ReportInputError's message: a path
  // running backwards in time, a non-finite value, an option out of range); empty when it
  // was. A run's outputs are still written, and the part that failed stays unmeasured.
  std::string map_error;
  std::string path_error;
};

// Places the board's output and computes every map and path metric. Bad input does not
// throw: the map and the path are scored separately, so a board estimate that runs backwards
// in time (path_error) does not cost the map metrics, and the other way round.
ScoredRun score_run(const RunRecord& record, const ScoringOptions& options = {});

// Copies the map and path metrics into the report's metrics (the run fills in the rest:
// collisions, mission_complete, times, SLAM step counts). A part with an error is left
// unmeasured (NaN: null in report.json, failing any criterion on it).
void set_scored_metrics(RunMetrics& metrics, const ScoredRun& scored);

}  // namespace rig::report
