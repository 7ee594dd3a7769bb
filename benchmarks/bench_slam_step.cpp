// Nanoseconds per scan on the host: the heading estimator, each SLAM stage and the whole
// OrthoSlam::step, over an exp1-like loop (exp1_loop.h: 271 values at 1 deg, 5 Hz, map at
// 1 Hz). Each benchmark iteration flies the whole loop; every step is timed on its own.
// Per step the fastest of the iterations is kept (an interrupt or a cache miss from another
// process is not the algorithm's cost), then the median and the maximum over the loop's
// steps are reported as counters <stage>_med_ns and <stage>_max_ns. scan_* is the board's
// per-scan work: heading + OrthoSlam::step.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "benchmarks/exp1_loop.h"
#include "benchmarks/slam_stages.h"

namespace {

using icam::bench::kStageCount;
using icam::bench::Stage;

struct ClockProbe {
  using Clock = std::chrono::steady_clock;
  Clock::time_point t0[kStageCount];
  double ns[kStageCount] = {};
  void begin(Stage s) { t0[static_cast<int>(s)] = Clock::now(); }
  void end(Stage s) {
    const auto t = Clock::now();
    ns[static_cast<int>(s)] = std::chrono::duration<double, std::nano>(t - t0[static_cast<int>(s)]).count();
  }
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void BM_SlamLoop(benchmark::State& state) {
  const std::vector<icam::bench::LoopScan> loop = icam::bench::make_exp1_loop();
  auto runner = std::make_unique<icam::bench::StageRunner>();
  const size_t n = loop.size();
  constexpr double kUnset = 1e300;
  // best[stage][step]: fastest over the iterations; stages that did not run stay unset.
  std::vector<std::vector<double>> best(kStageCount + 1, std::vector<double>(n, kUnset));
  const int kScan = kStageCount;  // heading + step
  for (auto _ : state) {
    runner->reset();
    for (size_t k = 0; k < n; ++k) {
      ClockProbe probe;
      runner->run(loop[k].scan, loop[k].now_ms, loop[k].update_map, probe);
      for (int s = 0; s < kStageCount; ++s) {
        if (s == static_cast<int>(Stage::kLineMap) && !loop[k].update_map) continue;
        best[s][k] = std::min(best[s][k], probe.ns[s]);
      }
      best[kScan][k] = std::min(best[kScan][k], probe.ns[static_cast<int>(Stage::kHeading)] +
                                                    probe.ns[static_cast<int>(Stage::kStep)]);
    }
    benchmark::DoNotOptimize(runner->slam().pose());
  }
  for (int s = 0; s <= kStageCount; ++s) {
    std::vector<double> v;
    for (double x : best[s]) if (x < kUnset) v.push_back(x);
    const std::string name = s == kScan ? "scan" : icam::bench::stage_name(static_cast<Stage>(s));
    state.counters[name + "_med_ns"] = median(v);
    state.counters[name + "_max_ns"] = v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
  }
  state.counters["steps"] = static_cast<double>(n);
  state.counters["map_lines"] = runner->slam().map().size();
  const auto& end = loop.back();
  state.counters["final_err_mm"] =
      1000.0 * std::hypot(runner->slam().pose().x_m - end.true_x_m, runner->slam().pose().y_m - end.true_y_m);
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(n));
}
BENCHMARK(BM_SlamLoop)->Iterations(20)->Unit(benchmark::kMillisecond);

// The whole step alone, in a plain Google Benchmark loop over the loop's scans (mean per
// scan; the SLAM restarts at the loop's end).
void BM_OrthoSlamStepMean(benchmark::State& state) {
  const std::vector<icam::bench::LoopScan> loop = icam::bench::make_exp1_loop();
  auto heading = std::make_unique<icam::heading::StandaloneHeadingEstimator<>>();
  auto slam = std::make_unique<icam::slam::StandaloneOrthoSlam<>>();
  std::vector<float> yaw(loop.size());
  heading->reset(0.0f);
  for (size_t k = 0; k < loop.size(); ++k) yaw[k] = heading->update(loop[k].scan).yaw_rad;
  size_t k = 0;
  slam->reset({});
  for (auto _ : state) {
    const auto r = slam->step(loop[k].scan, yaw[k], loop[k].now_ms, loop[k].update_map);
    benchmark::DoNotOptimize(r);
    if (++k == loop.size()) {
      k = 0;
      state.PauseTiming();
      slam->reset({});
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_OrthoSlamStepMean);

}  // namespace

BENCHMARK_MAIN();
