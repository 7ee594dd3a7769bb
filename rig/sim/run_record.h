// The run folder: everything a run produced, written as the run goes and flushed, so a run
// that is interrupted (Ctrl-C, SIGTERM, a firmware that dies) keeps all it had up to then.
#pragma once
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace rig::sim {

// A text file appended line by line and flushed after each line, or (flush_period_s > 0)
// after the first line once flush_period_s of wall time has passed since the last flush,
// and when closed: a line at 50 Hz of simulated time is a write per 20 ms of simulated
// time, a system call per two lockstep ticks at 100x (docs/performance.md), and a run that
// is killed without warning (SIGKILL) loses at most that period; SIGINT, SIGTERM and a rig
// fault close the files.
class LineFile {
 public:
  LineFile() = default;
  explicit LineFile(const std::filesystem::path& path, std::string_view header = {}, double flush_period_s = 0.0);
  void line(std::string_view text);
  bool is_open() const { return file_ != nullptr; }

 private:
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, Closer> file_;
  std::chrono::steady_clock::duration flush_period_{};
  std::chrono::steady_clock::time_point last_flush_{};
};

// s of wall time between flushes of the two per-step files (ground truth, board poses).
// Events stay flushed line by line: tests and tools follow them during a run.
inline constexpr double kStepFileFlushPeriodS = 0.2;

class RunRecord {
 public:
  // Creates the folder (and parents). Throws std::runtime_error when it cannot.
  explicit RunRecord(std::filesystem::path dir);

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path path(std::string_view name) const { return dir_ / std::string(name); }

  // One event per line in events.jsonl: {"t_s":..., "kind":..., ...fields}.
  void event(double t_s, std::string_view kind, nlohmann::json fields = nlohmann::json::object());
  // Writes a whole file atomically (temp file + rename), e.g. report.json during the run.
  void write_atomically(std::string_view name, std::string_view content) const;

  LineFile& ground_truth() { return ground_truth_; }
  LineFile& board_pose() { return board_pose_; }
  uint64_t events_written() const { return events_written_; }

 private:
  std::filesystem::path dir_;
  LineFile events_;
  LineFile ground_truth_;
  LineFile board_pose_;
  uint64_t events_written_ = 0;
};

// The default run folder: runs/<YYYYmmdd-HHMMSS>-<scenario name>/.
std::filesystem::path default_run_dir(std::string_view scenario_name);

}  // namespace rig::sim
