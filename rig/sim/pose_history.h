// The vehicle's true pose over the last few seconds at the physics step, so the Hokuyo twin
// can cast each step of its sweep from where the vehicle was when that step was emitted
// (a 25 ms sweep is not a snapshot).
#pragma once
#include <cmath>
#include <cstddef>
#include <deque>

namespace rig::sim {

struct TruePose {
  double t_s = 0.0;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double yaw_rad = 0.0, roll_rad = 0.0, pitch_rad = 0.0;
};

class PoseHistory {
 public:
  explicit PoseHistory(double keep_s = 2.0) : keep_s_(keep_s) {}

  void add(const TruePose& p) {
    has_last_ = false;  // the answer kept for the last query may have changed
    poses_.push_back(p);
    while (!poses_.empty() && poses_.front().t_s < p.t_s - keep_s_) {
      poses_.pop_front();
      if (cursor_ > 0) --cursor_;
    }
  }

  // Linear interpolation (yaw on the circle); clamps to the oldest/newest pose kept. The
  // Hokuyo twin asks for nearly increasing times (one sweep after another), so the search
  // starts where the last one ended: this is on the hot path (three casts per laser step).
  // The twin asks three times for each step's pose (the beam's centre and both edges), so
  // the last answer is kept until the next add().
  TruePose at(double t_s) const {
    if (has_last_ && t_s == last_query_s_) return last_;
    last_ = interpolate(t_s);
    last_query_s_ = t_s;
    has_last_ = true;
    return last_;
  }

  bool empty() const { return poses_.empty(); }
  const TruePose& latest() const { return poses_.back(); }

 private:
  // Linear interpolation (yaw on the circle); clamps to the oldest/newest pose kept.
  TruePose interpolate(double t_s) const {
    if (poses_.empty()) return {};
    if (t_s <= poses_.front().t_s) return poses_.front();
    if (t_s >= poses_.back().t_s) return poses_.back();
    std::size_t i = cursor_ < poses_.size() - 1 ? cursor_ : poses_.size() - 2;
    while (i > 0 && poses_[i].t_s > t_s) --i;
    while (i + 2 < poses_.size() && poses_[i + 1].t_s < t_s) ++i;
    cursor_ = i;
    const TruePose& a = poses_[i];
    const TruePose& b = poses_[i + 1];
    const double span = b.t_s - a.t_s;
    const double w = span > 0 ? (t_s - a.t_s) / span : 0.0;
    auto lerp = [w](double u, double v) { return u + (v - u) * w; };
    return {t_s, lerp(a.x_m, b.x_m), lerp(a.y_m, b.y_m), lerp(a.z_m, b.z_m),
            wrap_pi(a.yaw_rad + wrap_pi(b.yaw_rad - a.yaw_rad) * w), lerp(a.roll_rad, b.roll_rad),
            lerp(a.pitch_rad, b.pitch_rad)};
  }

  // Into (-pi, pi]; the angles here are at most a few turns off, so no division is needed.
  static double wrap_pi(double a) {
    while (a > M_PI) a -= 2.0 * M_PI;
    while (a <= -M_PI) a += 2.0 * M_PI;
    return a;
  }

  double keep_s_;
  std::deque<TruePose> poses_;
  mutable std::size_t cursor_ = 0;
  mutable bool has_last_ = false;
  mutable double last_query_s_ = 0.0;
  mutable TruePose last_;
};

}  // namespace rig::sim
