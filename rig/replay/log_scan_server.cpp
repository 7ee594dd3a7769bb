#include "rig/replay/log_scan_server.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rig::replay {
namespace {
// s: a step's emission time is within its sweep by construction; this keeps a value computed
// as start + s/ARES * period from rounding into the next sweep.
constexpr double kSweepEpsilonS = 1e-9;
}  // namespace

LogScanServer::LogScanServer(const CarmenLog& log, std::vector<double> scan_t_s, std::size_t first_scan,
                             StepMap map, const devices::hokuyo::HokuyoModel& model, double no_return_m)
    : log_(log),
      t_s_(std::move(scan_t_s)),
      first_scan_(first_scan),
      map_(std::move(map)),
      model_(model),
      no_return_m_(no_return_m),
      period_s_(model.period_s()),
      rad_per_step_(2.0 * std::numbers::pi / static_cast<double>(model.ares)) {}

void LogScanServer::start_at(double origin_s) {
  if (started_) return;
  started_ = true;
  origin_s_ = origin_s;
}

double LogScanServer::log_time_s(double t_s) const { return t_s_.at(first_scan_) + (t_s - origin_s_); }

std::size_t LogScanServer::scan_at(double sweep_start_s) const {
  const double t = log_time_s(sweep_start_s);
  // The latest scan at or before t, never before the first served one.
  const auto it = std::upper_bound(t_s_.begin() + static_cast<std::ptrdiff_t>(first_scan_), t_s_.end(), t);
  const auto k = static_cast<std::size_t>(it - t_s_.begin());
  return k == first_scan_ ? first_scan_ : k - 1;
}

bool LogScanServer::finished(double t_s) const { return started_ && log_time_s(t_s) > t_s_.back(); }

devices::hokuyo::RangeSample LogScanServer::sample(double t_s, double angle_rad) {
  devices::hokuyo::RangeSample none;  // hit = false: nothing within reach
  if (!started_ && device_ != nullptr && device_->streaming()) start_at(device_->stream_started_s());
  if (!started_) return none;
  // The twin powers on at t = 0: sweep k starts at k * period.
  const auto sweep = static_cast<int64_t>(std::floor(t_s / period_s_ + kSweepEpsilonS));
  const double sweep_start_s = static_cast<double>(sweep) * period_s_;
  if (sweep_start_s + kSweepEpsilonS < origin_s_) return none;
  if (sweep != current_sweep_) {
    current_sweep_ = sweep;
    current_scan_ = scan_at(sweep_start_s);
    served_.push_back({sweep_start_s, sweep, current_scan_});
  }
  const double s = std::round(angle_rad / rad_per_step_ + static_cast<double>(model_.afrt));
  if (s < 0.0 || s >= static_cast<double>(map_.beam_of_step.size())) return none;
  const int32_t beam = map_.beam_of_step[static_cast<std::size_t>(s)];
  if (beam < 0) return none;
  const std::vector<double>& ranges = log_.scans[current_scan_].ranges_m;
  if (static_cast<std::size_t>(beam) >= ranges.size()) return none;  // a shorter scan than the first
  const double r = ranges[static_cast<std::size_t>(beam)];
  if (!(r < no_return_m_)) return none;
  devices::hokuyo::RangeSample hit;
  hit.hit = true;
  hit.range_m = r;
  hit.surface = devices::hokuyo::Surface::kPlain;
  hit.incidence_rad = 0.0;  // the SICK measured it: the twin must not drop it as grazing
  return hit;
}

devices::hokuyo::RangeSource LogScanServer::source() {
  return [this](double t_s, double angle_rad) { return sample(t_s, angle_rad); };
}

}  // namespace rig::replay
