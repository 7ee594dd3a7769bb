// The logged scans as the Hokuyo twin's world (a devices::hokuyo::RangeSource), for
// `--through-wire`. The rig's simulated time runs at the log's pace from the moment the twin
// accepted the board's MD (start_at): a sweep starting at simulated time t shows the latest
// logged scan at or before log time start + (t - origin), as a real sensor shows the world at
// the time it turns. Each step carries the logged beam the step map puts on it (StepMap), or
// nothing ("no return"). The sweep, not the step, picks the logged scan, so one block never
// mixes two logged scans.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rig/devices/hokuyo/hokuyo_device.h"
#include "rig/devices/hokuyo/hokuyo_model.h"
#include "rig/devices/hokuyo/range_source.h"
#include "rig/replay/carmen_log.h"
#include "rig/replay/scip_step_map.h"

namespace rig::replay {

// One sweep the twin measured (only the sweeps an MD stream sends are measured).
struct ServedSweep {
  double start_s = 0.0;    // simulated time of its step 0
  int64_t sweep = 0;       // the twin's turn index since power-on
  std::size_t scan = 0;    // the logged scan it showed
};

class LogScanServer {
 public:
  // scan_t_s: each logged scan's time on the replay's clock (scan_clock); first_scan: the
  // first scan served (the replay's start); no_return_m: logged ranges at or beyond are the
  // SICK's "no return" and are served as nothing within reach.
  LogScanServer(const CarmenLog& log, std::vector<double> scan_t_s, std::size_t first_scan,
                StepMap map, const devices::hokuyo::HokuyoModel& model, double no_return_m);

  // The first sweep starting at or after origin_s shows first_scan. Until then every step is
  // "no return" (the board is still connecting). Only the first call counts.
  void start_at(double origin_s);
  // Start when this twin starts streaming (the time it accepted the MD), checked at every
  // sample: a sweep sampled in the same advance() as the MD still shows the log.
  void follow(const devices::hokuyo::HokuyoDevice* device) { device_ = device; }
  bool started() const { return started_; }
  double origin_s() const { return origin_s_; }

  // The logged scan a sweep starting at sweep_start_s shows (first_scan before the log's
  // second scan); only meaningful once started.
  std::size_t scan_at(double sweep_start_s) const;
  // Log time [s, on the replay clock] shown at simulated time t_s.
  double log_time_s(double t_s) const;
  // True once the log is over at simulated time t_s (past the last scan's time).
  bool finished(double t_s) const;

  devices::hokuyo::RangeSample sample(double t_s, double angle_rad);
  devices::hokuyo::RangeSource source();

  const std::vector<ServedSweep>& served() const { return served_; }

 private:
  const CarmenLog& log_;
  std::vector<double> t_s_;
  std::size_t first_scan_;
  StepMap map_;
  const devices::hokuyo::HokuyoModel& model_;
  double no_return_m_;
  double period_s_;
  double rad_per_step_;
  const devices::hokuyo::HokuyoDevice* device_ = nullptr;
  bool started_ = false;
  double origin_s_ = 0.0;
  int64_t current_sweep_ = -1;
  std::size_t current_scan_ = 0;
  std::vector<ServedSweep> served_;
};

}  // namespace rig::replay
