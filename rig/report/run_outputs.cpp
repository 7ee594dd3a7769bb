#include "rig/report/run_outputs.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <system_error>

#include "rig/report/errors.h"
#include "rig/report/map_csv.h"

namespace rig::report {
namespace {

std::string value(double v, const char* unit, int decimals) {
  if (!std::isfinite(v)) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f%s", decimals, v, unit);
  return buf;
}

}  // namespace

std::vector<std::string> metrics_caption(const RunMetrics& m) {
  return {
      "map: " + std::to_string(m.map_lines) + (m.map_lines == 1 ? " line, " : " lines, ") +
          std::to_string(m.double_lines) +
          (m.double_lines == 1 ? " double line" : " double lines") + ", error " +
          value(m.map_mean_error_m, " m", 3) + " mean / " + value(m.map_max_error_m, " m", 3) +
          " max",
      "map: precision " + value(m.map_precision, "", 2) + ", wall recall " +
          value(m.wall_recall, "", 2),
      "path: ATE " + value(m.ate_rms_m, " m", 2) + " RMS, heading " +
          value(m.heading_rms_deg, " deg", 1) + " RMS, loop closure " +
          value(m.loop_closure_error_m, " m", 2),
  };
}

void write_run_outputs(const std::filesystem::path& folder, const RunRecord& record,
                       const ScoredRun& scored, const Report& report,
                       const RunOutputOptions& options) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw ReportWriteError("cannot create " + folder.string() + ": " + ec.message());
  MapSvgInput svg;
  svg.plan = record.plan;
  svg.map = scored.map;
  svg.true_path = record.true_path;
  svg.estimated_path = scored.estimate;
  svg.scans = record.scans;
  svg.start = record.start;
  if (options.show_missed_walls)
    for (const WallCoverage& c : scored.map_metrics.recall.walls)
      svg.missed_walls.insert(svg.missed_walls.end(), c.missed.begin(), c.missed.end());
  MapSvgOptions svg_options = options.svg;
  if (svg_options.caption.empty() && options.caption_metrics) svg_options.caption = metrics_caption(report.metrics);
  std::string failures;
  auto attempt = [&](const std::string& name, auto&& write) {
    try {
      write();
    } catch (const std::exception& e) {
      failures += (failures.empty() ? "" : "; ") + name + ": " + e.what();
    }
  };
  attempt(options.map_stem + ".svg",
          [&] { write_map_svg(folder / (options.map_stem + ".svg"), svg, svg_options); });
  attempt(options.map_stem + ".pgm/.yaml", [&] {
    write_map_server_pair(folder, options.map_stem, rasterise_lines(scored.map, options.grid));
  });
  attempt(options.map_stem + "_lines.csv", [&] {
    write_map_lines_csv(folder / (options.map_stem + "_lines.csv"), record.board_lines,
                        record.start);
  });
  // Last: a reader that sees the new report.json finds the files it describes.
  write_report_json(folder / "report.json", report);
  if (!failures.empty()) throw ReportWriteError("some run outputs were not written: " + failures);
}

}  // namespace rig::report
