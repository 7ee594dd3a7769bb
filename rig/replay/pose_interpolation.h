// Poses at other times than they were estimated: linear in position and in (wrapped) yaw
// between the two estimates around each time. `--through-wire` scores the board's poses at
// every logged scan's time this way as well, because the board (5 Hz) does not see every
// scan of a log logged faster.
#pragma once

#include <algorithm>
#include <vector>

#include "rig/replay/kuemmerle_score.h"
#include "rig/replay/se2.h"

namespace rig::replay {

// sorted: by t_s. Each time within [first, last] gets a pose; times outside are skipped
// (nothing is extrapolated).
inline std::vector<TimedPose> interpolate_poses(const std::vector<TimedPose>& sorted, const std::vector<double>& times_s) {
  std::vector<TimedPose> out;
  if (sorted.empty()) return out;
  for (const double t : times_s) {
    if (t < sorted.front().t_s || t > sorted.back().t_s) continue;
    const auto it = std::lower_bound(sorted.begin(), sorted.end(), t,
                                     [](const TimedPose& p, double v) { return p.t_s < v; });
    if (it->t_s == t) {
      out.push_back(*it);
      continue;
    }
    const TimedPose& b = *it;
    const TimedPose& a = *(it - 1);
    const double f = (t - a.t_s) / (b.t_s - a.t_s);
    out.push_back({t, {a.pose.x_m + f * (b.pose.x_m - a.pose.x_m), a.pose.y_m + f * (b.pose.y_m - a.pose.y_m),
                       wrap_pi(a.pose.yaw_rad + f * wrap_pi(b.pose.yaw_rad - a.pose.yaw_rad))}});
  }
  return out;
}

}  // namespace rig::replay
