// `benchrig replay LOG`: a real CARMEN laser log through the firmware's SLAM core, scored
// against the Kümmerle et al. (2009) relations (rig/replay/README.md).
#include <cmath>
#include <cstring>
#include <ctime>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rig/cli/command.h"
#include "rig/cli/exit_codes.h"
#include "rig/replay/gz_file.h"
#include "rig/replay/replay_outputs.h"
#include "rig/replay/through_wire.h"
#include "target/heading/param_check.h"
#include "target/slam/param_check.h"

namespace rig::cli {
namespace {

std::filesystem::path default_replay_dir(const std::string& log) {
  std::string stem = std::filesystem::path(log).filename().string();
  for (const char* ext : {".gz", ".clf", ".log"})
    if (stem.size() > std::strlen(ext) && stem.ends_with(ext)) stem.resize(stem.size() - std::strlen(ext));
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
  return std::filesystem::path("runs") / (std::string(stamp) + "-replay-" + stem);
}

std::string fixed(double v, int digits) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

}  // namespace

Command add_replay_command(CLI::App& app) {
  struct Args {
    std::string log;
    std::optional<std::string> relations;
    std::string out;
    bool odometry = false;
    bool heading_only = false;
    bool quiet = false;
    bool corrected = false;
    bool through_wire = false;
    std::string wire_model = "utm-30lx";
    std::size_t max_scans = 0;
    bool beam_steps = false;
    std::string icam_host;
    std::string spacing = "n-1";
    std::optional<double> scan_period_ms;
    rig::replay::ReplayOptions options = rig::replay::real_log_options();
    std::vector<std::string> params;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "replay", "replay a real CARMEN laser log through the firmware's SLAM (offline) and score it");
  cmd->add_option("log", a->log, "CARMEN log (.clf, .log, gzip or plain), e.g. ../shared/datasets/kuemmerle2009/aces.from-bag.clf.gz")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--relations", a->relations, "ground-truth relations (Kümmerle et al. 2009) to score against")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "run folder (default runs/<date-time>-replay-<log>/)");
  cmd->add_flag("--odometry", a->odometry,
                "use the logged odometry as the motion prior: its yaw change is the heading prediction, its "
                "move (rotated by the heading) OrthoSlam's position prior");
  cmd->add_flag("--odometry-heading-only", a->heading_only,
                "with --odometry: the yaw change only, no position prior (the earlier --odometry)");
  cmd->add_flag("--quiet", a->quiet, "no summary on stdout");
  cmd->add_flag("--through-wire", a->through_wire,
                "serve the logged ranges from the Hokuyo twin over SCIP to icam-host (spawned over ptys, "
                "lockstep) and score the SLAM board's telemetry poses (rig/replay/README.md)");
  cmd->add_option("--wire-model", a->wire_model, "with --through-wire: the twin's model (utm-30lx: 0.25 deg steps)")
      ->check(CLI::IsMember({"utm-30lx", "urg-04lx"}));
  cmd->add_flag("--beam-steps", a->beam_steps,
                "with --through-wire: the board asks the laser for the steps that carry beams at one value a step "
                "(cluster 1) instead of its UAV configuration (1 deg values)");
  cmd->add_option("--max-scans", a->max_scans, "with --through-wire: only this many scans from the start (0: all)");
  cmd->add_option("--icam-host", a->icam_host, "with --through-wire: the firmware host build (default: beside benchrig)");
  cmd->add_option("--beam-spacing", a->spacing,
                  "n-1: beam i at -90 + i*180/(n-1) deg (the from-bag files, default); n: 180/n (classic CARMEN readers)")
      ->check(CLI::IsMember({"n-1", "n"}));
  cmd->add_flag("--corrected-poses", a->corrected,
                "the FLASER x y theta are a corrected reference path (Radish corrected logs): report the "
                "longest straight run's mapped length against it");
  cmd->add_option("--scan-period-ms", a->scan_period_ms,
                  "replay on this nominal scan period instead of the log's clock (used anyway when the "
                  "log's clock runs backwards or jumps)")
      ->check(CLI::Range(1.0, 10000.0));
  cmd->add_option("--map-period-s", a->options.map_period_s, "map update period in log time [s] (0: every scan)")
      ->check(CLI::Range(0.0, 10.0));
  cmd->add_option("--max-speed-mps", a->options.slam.max_speed_mps, "SLAM speed bound [m/s]")
      ->check(CLI::Range(0.1, 5.0));
  cmd->add_option("--max-search-m", a->options.slam.max_search_m, "SLAM largest search bound [m]")
      ->check(CLI::Range(0.2, 5.0));
  std::string known;
  for (const auto& n : rig::replay::param_names()) known += (known.empty() ? "" : ", ") + n;
  cmd->add_option("--param", a->params, "override a SLAM or heading parameter, NAME=VALUE (repeatable); names: " + known);
  return {cmd, [a] {
            rig::replay::ReplayOptions o = a->options;
            for (const std::string& p : a->params) {
              const auto eq = p.find('=');
              try {
                if (eq == std::string::npos) throw std::invalid_argument("--param " + p + ": expected NAME=VALUE");
                rig::replay::set_param(o, p.substr(0, eq), std::stod(p.substr(eq + 1)));
              } catch (const std::exception& e) {
                std::cerr << "benchrig replay: --param " << p << ": " << e.what() << "\n";
                return kBadInput;
              }
            }
            // The tables' own range checks, so an override outside them is refused by name.
            for (const icam::control::ParamIssue issue :
                 {icam::slam::check(o.slam), icam::heading::check(o.heading), icam::slam::check(o.scan_translation),
                  icam::slam::check(o.scan_icp)}) {
              if (!issue.ok()) {
                std::cerr << "benchrig replay: parameter " << issue.field << " is out of its range (see its table)\n";
                return kBadInput;
              }
            }
            o.use_odometry = a->odometry;
            if (!a->through_wire && (a->beam_steps || a->max_scans > 0 || a->wire_model != "utm-30lx" || !a->icam_host.empty())) {
              std::cerr << "benchrig replay: --beam-steps, --max-scans, --wire-model and --icam-host need --through-wire\n";
              return kBadInput;
            }
            if (a->heading_only && !a->odometry) {
              std::cerr << "benchrig replay: --odometry-heading-only needs --odometry\n";
              return kBadInput;
            }
            o.odometry_position_prior = !a->heading_only;
            o.spacing = a->spacing == "n" ? rig::replay::BeamSpacing::kClassicCarmen
                                          : rig::replay::BeamSpacing::kFullSpan;
            if (a->scan_period_ms) o.forced_scan_period_s = *a->scan_period_ms / 1000.0;
            const std::filesystem::path out = a->out.empty() ? default_replay_dir(a->log) : std::filesystem::path(a->out);
            rig::replay::Replayer replayer;
            if (a->through_wire) {
              // What the board computes: no learnt yaw rate (its prediction is the vehicle's yaw
              // change), no position prior (the UAV has no odometry).
              o.heading_rate_gain = 0.0;
              o.odometry_position_prior = false;
              rig::replay::WireOptions w;
              w.icam_host = a->icam_host;
              w.ports_dir = out / "ports";
              w.model = a->wire_model;
              w.max_scans = a->max_scans;
              w.beam_steps = a->beam_steps;
              w.progress = !a->quiet;
              replayer = [w](const rig::replay::CarmenLog& log, const rig::replay::ReplayOptions& opt,
                             nlohmann::ordered_json* wire) { return rig::replay::replay_through_wire(log, opt, w, wire); };
            }
            rig::replay::ReplayRun run;
            try {
              run = rig::replay::run_replay(a->log, a->relations, o, a->corrected, replayer);
            } catch (const rig::replay::LogReadError& e) {
              std::cerr << "benchrig replay: " << e.what() << "\n";
              return kBadInput;
            } catch (const std::exception& e) {
              std::cerr << "benchrig replay: through the wire: " << e.what() << "\n";
              return kRigFault;
            }
            rig::replay::write_replay_outputs(out, run);
            if (run.wire.contains("warning"))
              std::cerr << "benchrig replay: warning: " << run.wire["warning"].get<std::string>() << "\n";
            for (const auto& e : run.log.errors) std::cerr << a->log << ": " << rig::replay::describe(e) << "\n";
            for (const auto& e : run.relation_errors)
              std::cerr << *a->relations << ": " << rig::replay::describe(e) << "\n";
            if (!a->quiet) {
              const auto& r = run.result;
              std::cout << "replay " << a->log << ": " << r.scans << " scans, " << r.slam_steps << " SLAM steps, "
                        << r.map.size() << " map lines, " << fixed(r.run_time_s, 1) << " s"
                        << (r.nominal_clock ? " (nominal clock)" : "") << "\n";
              if (run.score) {
                const auto& s = *run.score;
                std::cout << "  relations: " << s.covered << " of " << s.relations << " covered";
                if (s.trans_error_mean_m)
                  std::cout << ", trans error " << fixed(*s.trans_error_mean_m, 3) << " +- "
                            << fixed(*s.trans_error_std_m, 3) << " m (median " << fixed(*s.trans_error_median_m, 3)
                            << " m), rot error " << fixed(*s.rot_error_mean_deg, 2) << " deg";
                std::cout << "\n";
                // The spans apart: the short relations are the motion estimate, the long the map.
                for (const auto& b : s.by_span) {
                  if (!b.trans_error_mean_m) continue;
                  std::cout << "    span " << fixed(b.min_span_s, 0) << "-"
                            << (std::isfinite(b.max_span_s) ? fixed(b.max_span_s, 0) : std::string("inf")) << " s: "
                            << b.covered << " relations, trans error " << fixed(*b.trans_error_mean_m, 3)
                            << " m (median " << fixed(*b.trans_error_median_m, 3) << " m, "
                            << fixed(100.0 * b.share_of_trans_error, 0) << " % of the sum), rot error "
                            << fixed(*b.rot_error_mean_deg, 2) << " deg\n";
                }
              }
              if (run.score_interpolated && run.score_interpolated->trans_error_mean_m) {
                const auto& s = *run.score_interpolated;
                std::cout << "  board poses interpolated at every scan: " << s.covered << " covered, trans error "
                          << fixed(*s.trans_error_mean_m, 3) << " +- " << fixed(*s.trans_error_std_m, 3)
                          << " m (median " << fixed(*s.trans_error_median_m, 3) << " m), rot error "
                          << fixed(*s.rot_error_mean_deg, 2) << " deg\n";
              }
              if (run.through_wire)
                std::cout << "  through the wire: " << run.wire.value("logged_scans_shown", 0) << " of "
                          << run.wire.value("scans_in_range", 0) << " logged scans reached the board, "
                          << run.wire.value("poses_matched", 0) << " poses\n";
              if (run.reference)
                std::cout << "  longest straight run: mapped " << fixed(run.reference->mapped_length_m, 1) << " m of "
                          << fixed(run.reference->run.reference_length_m, 1) << " m (ratio "
                          << fixed(run.reference->length_ratio, 3) << ")\n";
              std::cout << "  " << (out / "report.json").string() << "\n";
            }
            if (!run.result.started) {
              std::cerr << "benchrig replay: no scan in the first " << o.max_start_scans
                        << " gave a heading; nothing replayed\n";
              return kCriteriaNotMet;
            }
            return kPassed;
          }};
}

}  // namespace rig::cli
