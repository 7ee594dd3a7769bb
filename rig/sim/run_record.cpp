#include "rig/sim/run_record.h"

#include <ctime>
#include <fstream>
#include <stdexcept>

namespace rig::sim {

LineFile::LineFile(const std::filesystem::path& path, std::string_view header, double flush_period_s)
    : file_(std::fopen(path.c_str(), "w")),
      flush_period_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(flush_period_s))) {
  if (!file_) throw std::runtime_error("cannot write " + path.string());
  if (!header.empty()) line(header);
}

void LineFile::line(std::string_view text) {
  if (!file_) return;
  std::fwrite(text.data(), 1, text.size(), file_.get());
  std::fputc('\n', file_.get());
  if (flush_period_.count() <= 0) {
    std::fflush(file_.get());
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (now - last_flush_ >= flush_period_) {
    std::fflush(file_.get());
    last_flush_ = now;
  }
}

RunRecord::RunRecord(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("cannot create run folder " + dir_.string() + ": " + ec.message());
  events_ = LineFile(path("events.jsonl"));
  ground_truth_ = LineFile(path("ground_truth.csv"), "t_s,x_m,y_m,z_m,yaw_rad,roll_rad,pitch_rad,vx_mps,vy_mps",
                           kStepFileFlushPeriodS);
  board_pose_ = LineFile(path("board_pose.csv"), "t_s,board_ms,x_m,y_m,yaw_rad", kStepFileFlushPeriodS);
}

void RunRecord::event(double t_s, std::string_view kind, nlohmann::json fields) {
  nlohmann::json e = {{"t_s", t_s}, {"kind", std::string(kind)}};
  for (auto& [k, v] : fields.items()) e[k] = v;
  events_.line(e.dump());
  ++events_written_;
}

void RunRecord::write_atomically(std::string_view name, std::string_view content) const {
  const auto final_path = path(name);
  const auto temp_path = path(std::string(name) + ".tmp");
  {
    std::ofstream out(temp_path, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + temp_path.string());
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + temp_path.string());
  }
  std::filesystem::rename(temp_path, final_path);
}

std::filesystem::path default_run_dir(std::string_view scenario_name) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
  return std::filesystem::path("runs") / (std::string(stamp) + "-" + std::string(scenario_name));
}

}  // namespace rig::sim
