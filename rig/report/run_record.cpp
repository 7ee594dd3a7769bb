#include "rig/report/run_record.h"

#include "rig/report/board_frame.h"
#include "rig/report/errors.h"

namespace rig::report {

ScoredRun score_run(const RunRecord& record, const ScoringOptions& options) {
  ScoredRun s;
  s.map = place_lines(record.board_lines, record.start);
  s.estimate = place_path(record.board_estimate, record.start);
  try {
    s.map_metrics = compute_map_metrics(record.plan, s.map, record.true_path, options.map);
  } catch (const ReportInputError& e) {
    s.map_error = e.what();
  }
  try {
    s.path_metrics = compute_path_metrics(record.true_path, s.estimate, options.path);
  } catch (const ReportInputError& e) {
    s.path_error = e.what();
  }
  return s;
}

void set_scored_metrics(RunMetrics& metrics, const ScoredRun& scored) {
  if (scored.map_error.empty()) set_map_metrics(metrics, scored.map_metrics);
  if (scored.path_error.empty()) set_path_metrics(metrics, scored.path_metrics);
}

}  // namespace rig::report
