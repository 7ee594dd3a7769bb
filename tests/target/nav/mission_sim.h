// The nav board's loop closed around the test copy of the AR100B model in a 2D world:
// each 5 Hz period the "SLAM board" scans the world at the true pose and senses the walls
// (rotated into the corridor frame), the nav board's Autopilot (wall follower + controllers)
// makes sticks (or the pilot does), and the physics runs 200 steps of 1 ms.
#pragma once
#include <cmath>
#include <functional>
#include <optional>
#include <random>
#include <vector>

#include "target/control/angle.h"
#include "target/nav/autopilot.h"
#include "target/nav/wall_sensing.h"
#include "tests/target/control/ar100b_test_model.h"
#include "tests/target/nav/corridor_world.h"

namespace icam::testing {

struct PeriodRecord {
  double t_s;
  Ar100bState truth;
  nav::NavOutput out;
  nav::WallReport walls;
  control::Sticks sticks;
  double true_left_m;  // perpendicular distance to the left wall at the axis flown (inf: none)
};

class MissionSim {
 public:
  MissionSim(World world, double x0, double y0, double yaw0, const nav::WallFollowerParams& np = {},
             const Ar100bTestModelParams& mp = {})
      : world_(std::move(world)), model_(mp, 11), autopilot_(np) {
    model_.state().x_m = x0;
    model_.state().y_m = y0;
    model_.state().yaw_rad = yaw0;
    slam_x_m_ = static_cast<float>(x0);
    applied_ = autopilot_.controller().hover_sticks();
  }

  // The laser's model (range noise) and a seed for it.
  ScanModel scan_model{};
  std::mt19937 scan_rng{5};
  // A world-frame force on the vehicle as a function of its true state (air flow near walls).
  std::function<void(Ar100bTestModel&)> disturb;

  // The SLAM board pauses while the vehicle turns on the spot; when this is set its pose
  // (x, y) stays frozen at the last value from before the turn, as a paused SLAM would leave it.
  bool freeze_pose_while_turning = false;

  // The SLAM does not measure x (no wall across x within the laser's reach: a long hall with a
  // short-range laser): its x is its prediction, which moves by the nav board's velocity (the
  // motion prior the SLAM board takes from NavState while the nav board dead-reckons). The
  // nav board is told so (x_measured false) and gets the vehicle's attitude.
  bool unmeasured_x = false;

  // The pilot's sticks for the periods where it returns a value (manual), else autonomous.
  std::function<std::optional<control::Sticks>(double)> pilot;

  // Runs until the phase is done (and held for hold_after_done_s) or max_s passed.
  void run(double max_s, double hold_after_done_s = 3.0) {
    double done_at = -1;
    while (t_s_ < max_s) {
      period();
      if (records_.back().out.phase == nav::MissionPhase::kDone && done_at < 0) done_at = t_s_;
      if (done_at >= 0 && t_s_ - done_at >= hold_after_done_s) break;
    }
  }

  void period() {
    control::Measurement m = model_.measure();
    if (freeze_pose_while_turning && turning_) {
      m.x_m = frozen_.x_m;
      m.y_m = frozen_.y_m;
    } else {
      frozen_ = m;
    }
    const auto& s = model_.state();
    if (unmeasured_x) {
      slam_x_m_ += autopilot_.controller().horizontal().vx_mps() * kDt;
      m.x_m = slam_x_m_;
    }
    const auto pts = scan(world_, s.x_m, s.y_m, s.yaw_rad, scan_model, &scan_rng);
    const float rotate = control::angle_diff(m.yaw_rad, follower().axis_yaw_rad());
    nav::NavInput in;
    in.x_m = m.x_m;
    in.y_m = m.y_m;
    in.yaw_rad = m.yaw_rad;
    in.z_m = m.z_m;
    in.walls = sensor_.sense(pts.data(), pts.size(), rotate);
    in.walls_fresh = true;
    in.x_measured = !unmeasured_x;
    in.attitude_valid = true;
    in.pitch_rad = static_cast<float>(s.pitch_cmd);
    in.roll_rad = static_cast<float>(-s.roll_cmd);  // the vehicle's convention: roll > 0 goes −y
    std::optional<control::Sticks> p = pilot ? pilot(t_s_) : std::nullopt;
    in.manual = p.has_value();
    const nav::AutopilotOutput ap = autopilot_.step(in, kDt, p ? &*p : nullptr);
    const nav::NavOutput& out = ap.nav;
    turning_ = out.turning;
    applied_ = ap.send_sticks ? ap.sticks : *p;
    const double left_dir = follower().axis_yaw_rad() + M_PI / 2;
    records_.push_back({t_s_, s, out, in.walls, applied_, world_.ray(s.x_m, s.y_m, left_dir)});
    for (int i = 0; i < 200; ++i) {
      if (disturb) disturb(model_);
      model_.step(applied_, 0.001);
    }
    t_s_ += kDt;
  }

  // The SLAM board's wall sensing table (default: the firmware's).
  void set_wall_sensing(const nav::WallSensingParams& p) { sensor_ = nav::WallSensor(p); }
  const nav::WallSensor& wall_sensor() const { return sensor_; }

  const std::vector<PeriodRecord>& records() const { return records_; }
  Ar100bTestModel& model() { return model_; }
  const nav::WallFollower& follower() const { return autopilot_.follower(); }
  double t_s() const { return t_s_; }

  static constexpr float kDt = 0.2f;

 private:
  World world_;
  Ar100bTestModel model_;
  nav::WallSensor sensor_;
  nav::Autopilot autopilot_;
  control::Sticks applied_;
  bool turning_ = false;
  control::Measurement frozen_{};
  float slam_x_m_ = 0.0f;  // unmeasured_x: the SLAM's predicted x
  std::vector<PeriodRecord> records_;
  double t_s_ = 0.0;
};

// The phases in the order they were entered (consecutive repeats collapsed).
inline std::vector<nav::MissionPhase> phase_sequence(const std::vector<PeriodRecord>& r) {
  std::vector<nav::MissionPhase> seq;
  for (const auto& p : r)
    if (seq.empty() || seq.back() != p.out.phase) seq.push_back(p.out.phase);
  return seq;
}

}  // namespace icam::testing
