// The horizontal velocity the cascade's inner loop acts on, per world axis.
//
// Dead reckoning from the attitude, corrected by the SLAM pose where the SLAM measures.
// The AR100B model of the paper (section 3): the attitude control holds roll/pitch, the tilt
// gives a horizontal force m·g·tan(angle) in the body frame (rotated into the world by the
// laser yaw), air friction takes c·|v|·v off it. Body axes: x forward, y left, z up; pitch > 0
// is nose down (accelerates +x), roll > 0 is the left side up (accelerates −y).
//
// Why not the differenced pose alone: (1) on an axis the SLAM does not measure (no wall across
// it within the laser's reach) its position is its own prediction, whose difference says
// nothing about the motion: in a long hall with a short-range laser the vehicle speeds up while
// the differenced pose reads 0, and the velocity loop winds up into the far wall; (2) the
// URG-04LX at 115200 bit/s gives a pose every ~400 ms, late by the scan's transfer: a velocity
// loop closed on that difference alone shakes the vehicle across the corridor. The attitude
// arrives at 20 Hz and says at once what the sticks did.
//
// The filter: each period the velocity is propagated by the model from the reported attitude.
// On each new pose of a measured axis, the pose's velocity (its difference over the two scans'
// stamps, not over control periods: the pose does not come every period) pulls it by a share
// pose_velocity_gain of the gap, a complementary filter: the attitude gives what changed since
// the last pose, the poses what it averages to. On an unmeasured axis the velocity is
// propagated only; its error stays bounded because the truth and the estimate both relax
// towards the speed the tilt sustains. Without the attitude (no vehicle state) the measured
// axes fall back to the differenced pose alone, the unmeasured ones only decay by friction.
// The first pose that measures an axis again starts its difference afresh.
//
// The pose's velocity is old: it is the mean over the two scans' interval (~400 ms with the
// URG-04LX), and the later scan is itself some 300 ms old when the pose is used. Compared with
// the current estimate, it pulls the estimate back towards the velocity of half a second ago:
// in the hall, stopping before a turn, the estimate lagged the vehicle by 0.3 s at 0.63 of its
// amplitude, a limit cycle that never met the stop test (75 s of hover). With
// match_pose_window the gap is taken against the estimator's own mean over the same interval
// (a ring of its past estimates, placed on its clock by the pose's age), and the correction
// is added to the ring as well, so the next pose's window does not count it twice.
// A window older than the ring, or between two of its entries, falls back to the current
// estimate (counted: unmatched_poses()).
#pragma once
#include <stdint.h>

#include "target/control/control_types.h"
#include "target/control/derivative_filter.h"

namespace icam::control {

// Parameter table of the estimator.
struct VelocityEstimatorParams {
  float velocity_filter_s = 0.0f;  // s, range [0, 1]: low-pass of the differenced position;
                                   //   0: any lag here costs more margin than the noise
  float gravity_mps2 = 9.81f;      // m/s², range [9.7, 9.9]
  // 1/m, range [0, 2]: air friction over mass, c/m (F_air = −c·|v|·v). The AR100B with the
  // ICAM: c = 0.82 kg/m (a terminal speed of 2.5 m/s at full stick, 17.5° of tilt), m = 1.65
  // kg; identify it on a vehicle from the speed a constant tilt settles at.
  float drag_per_m = 0.495f;
  float max_speed_mps = 3.0f;        // m/s, range [0.5, 5]: bound of the estimated speed
  // range [0.05, 1]: share of the gap (pose velocity − propagated velocity) taken on each new
  // pose. The attitude does not see external forces (a gust, air flow near a wall): only the
  // poses do, through this gain. 0.25 let faults_room_gust's 1.5 m/s gust push the vehicle
  // into the wall; 0.4 and 0.6 hold it; 1 (the difference alone) shook the vehicle across
  // the hall with the URG-04LX's pose every ~400 ms.
  float pose_velocity_gain = 0.4f;
  // Compare each pose's velocity with the estimate's own mean over the pose's interval (true)
  // or with the current estimate (false: a lag of the pose's age plus half its interval).
  bool match_pose_window = true;
};

// One period's input is the controllers' Measurement (control_types.h): the SLAM position and
// which axes it measured, the laser yaw, the attitude the vehicle reports and the pose's stamp
// (z is not used here).
using VelocityInput = Measurement;

class VelocityEstimator {
 public:
  explicit VelocityEstimator(const VelocityEstimatorParams& params = {});

  void update(const VelocityInput& in, float dt_s);
  void reset();

  float vx_mps() const { return x_.v_mps; }
  float vy_mps() const { return y_.v_mps; }
  // The axis' velocity is dead reckoning this period (its position is not measured).
  bool x_dead_reckoning() const { return !x_.measured; }
  bool y_dead_reckoning() const { return !y_.measured; }
  // Poses whose interval the ring did not cover (too old, or shorter than a period): their
  // gap was taken against the current estimate.
  uint32_t unmatched_poses() const { return unmatched_poses_; }

  // Periods of past estimates kept: 3.2 s at 5 Hz, beyond any pose's age plus interval that
  // the pose timeout (boardlink) lets through.
  static constexpr uint8_t kHistoryPeriods = 16;

 private:
  struct Axis {
    DerivativeFilter diff;
    float v_mps = 0.0f;
    bool measured = true;
    bool last_pose_measured = false;  // the previous pose measured this axis (its difference counts)
    explicit Axis(float filter_s) : diff(filter_s) {}
  };
  // The estimates of past periods, on the estimator's own clock (the sum of its periods).
  struct History {
    uint32_t t_ms[kHistoryPeriods] = {};
    float vx_mps[kHistoryPeriods] = {};
    float vy_mps[kHistoryPeriods] = {};
    uint8_t next = 0;
    uint8_t count = 0;
  };
  void propagate(Axis& a, float accel_mps2, float dt_s);
  // The velocity the pose's interval is compared with: the ring's mean over it, or the current.
  float estimate_over(const Axis& a, const float* ring_mps, uint32_t t0_ms, uint32_t t1_ms, bool* matched) const;
  void correct(Axis& a, float* ring_mps, float position_m, bool measured, bool attitude, bool new_position,
               float position_dt_s, uint32_t t0_ms, uint32_t t1_ms);
  void record();

  VelocityEstimatorParams params_;
  Axis x_;
  Axis y_;
  uint32_t last_stamp_ms_ = 0;
  bool have_stamp_ = false;
  History history_;
  uint32_t clock_ms_ = 0;
  uint32_t unmatched_poses_ = 0;
};

}  // namespace icam::control
