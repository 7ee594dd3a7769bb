// The files a run leaves in its output folder, written together so they always agree:
//   report.json      the verdict and the metrics (report_json.h)
//   map.svg          the figure (map_svg.h)
//   map.pgm/map.yaml the final map for ROS map_server (occupancy_map.h)
//   map_lines.csv    the final map's lines (map_csv.h)
// Each file is replaced atomically, so calling this again during a run is safe for readers.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "rig/report/map_svg.h"
#include "rig/report/occupancy_map.h"
#include "rig/report/report_json.h"
#include "rig/report/run_record.h"

namespace rig::report {

// The key numbers for the figure, three short lines so they fit a small drawing:
//   "map: 14 lines, 1 double line, error 0.031 m mean / 0.150 m max"
//   "map: precision 0.93, wall recall 0.95"
//   "path: ATE 0.17 m RMS, heading 1.2 deg RMS, loop closure -"
// Unmeasured values print as "-".
std::vector<std::string> metrics_caption(const RunMetrics& metrics);

struct RunOutputOptions {
  MapSvgOptions svg;  // svg.altitude_m should match the scoring altitude; an empty
                      // svg.caption is filled with metrics_caption() when caption_metrics
  bool caption_metrics = true;  // false: a figure without a caption (benchrig's map.svg)
  OccupancyMapOptions grid;
  std::string map_stem = "map";    // map.svg, map.pgm, map.yaml
  bool show_missed_walls = false;  // draw visible-but-unmapped wall parts in red
};

// Writes the four outputs into `folder` (created if missing). report.json is written even
// when another output fails (a map too large to rasterise must not cost the verdict); then a
// ReportWriteError names every output that failed and why.
void write_run_outputs(const std::filesystem::path& folder, const RunRecord& record,
                       const ScoredRun& scored, const Report& report,
                       const RunOutputOptions& options = {});

}  // namespace rig::report
