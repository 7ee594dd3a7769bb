// Keyframes: the pose at each map update (1 Hz on the board) and, per axis, the uncertainty
// the estimate gathered up to it, so that a loop closure can spread its correction over the
// stretch that drifted (loop_closure.h) and move the map lines anchored there with it.
//
// Uncertainty per axis is a cumulative variance [m^2] along the trajectory: each step adds
// (growth x dt) where the growth rate is small while the axis is measured against the map
// (keyframe_measured_growth_mps) and large while it is dead-reckoned (unmeasured_growth_mps);
// the least-squares correction of a 1-D pose chain pinned at both ends gives each keyframe
// the share of the correction that its cumulative variance since the pinned end is of the
// whole (measured stretches get little, dead-reckoned stretches most).
//
// Fixed capacity (kMaxKeyframes). When the chain is full, every other keyframe is dropped
// and from then on only every second map update is held (the stride doubles; the newest
// is always held too): the chain always covers the whole flight at an even spacing, half
// the resolution each time it fills (a keyframe a second, then every 2 s, 4 s, ...).
// Nothing is lost of the uncertainty (it is cumulative); a map line anchored to a dropped
// keyframe is corrected by interpolation between the kept keyframes around it.
#pragma once
#include <stdint.h>

#include "protocol/common/fixed_vector.h"
#include "target/slam/map_line.h"
#include "target/slam/slam_params.h"

namespace icam::slam {

struct Keyframe {
  uint32_t seq = 0;         // 0, 1, 2, ... since reset (map lines hold its low 16 bits)
  float x_m = 0.0f;         // the pose, corrected by every loop closure since
  float y_m = 0.0f;
  float var_x_m2 = 0.0f;    // cumulative variance of x from the start to this keyframe
  float var_y_m2 = 0.0f;
};

// The correction of one axis over the chain: keyframes after `from_seq` (the pinned end:
// the keyframe of the old map lines the loop matched) move by correction_m times their
// share of the variance gathered between from_seq and now.
struct AxisCorrection {
  bool world_x = true;      // x (else y)
  float correction_m = 0.0f;
  uint32_t from_seq = 0;
  float from_var_m2 = 0.0f;  // cumulative variance at the pinned end
  float now_var_m2 = 0.0f;   // ... and at the current pose (the other end)
  // The correction at a point of the chain of cumulative variance var_m2.
  float at(float var_m2) const;
};

class KeyframeChain {
 public:
  void clear();
  // A new keyframe at the current pose with the cumulative variances; when full, every
  // other keyframe is dropped first (thinned() counts it). Returns its seq.
  uint32_t push(float x_m, float y_m, float var_x_m2, float var_y_m2);
  uint16_t size() const { return static_cast<uint16_t>(frames_.size()); }
  bool empty() const { return frames_.empty(); }
  const Keyframe& operator[](uint16_t i) const { return frames_[i]; }
  const Keyframe* begin() const { return frames_.begin(); }
  const Keyframe* end() const { return frames_.end(); }
  // Seq of the newest keyframe (0 when empty: check empty()).
  uint32_t newest_seq() const { return frames_.empty() ? 0 : frames_.back().seq; }
  // The full seq of a map line's 16-bit anchor (the newest seq with those low bits that is
  // not newer than the newest keyframe).
  uint32_t unwrap(uint16_t anchor) const;
  // Cumulative variance of one axis at a seq, interpolated between the kept keyframes
  // around it (before the first kept one: the first one's; after the newest: the newest's).
  float variance_at(uint32_t seq, bool world_x) const;
  // Moves the keyframes after c.from_seq by their share of the correction.
  void apply(const AxisCorrection& c);
  // Times the chain was full and thinned, since clear().
  uint32_t thinned() const { return thinned_; }

 private:
  void thin();
  icam::FixedVector<Keyframe, kMaxKeyframes> frames_;
  uint32_t next_seq_ = 0;
  uint32_t stride_ = 1;  // map updates between held keyframes (doubles at each thinning)
  uint32_t thinned_ = 0;
};

}  // namespace icam::slam
