#include "target/slam/ortho_slam.h"

#include <math.h>

#include "target/slam/see_through.h"

namespace icam::slam {
namespace {
constexpr float kSecondsPerMillisecond = 0.001f;
constexpr float kMetresPerMillimetre = 0.001f;
constexpr uint32_t kBackwardsMs = 0x80000000u;

// The velocity is bounded by what the vehicle can do (a tiny dt must not make it huge).
float clamp_speed(float v_mps, float max_mps) {
  if (v_mps > max_mps) return max_mps;
  if (v_mps < -max_mps) return -max_mps;
  return v_mps;
}
// The velocity one step shows on an axis: the step's move, or, for an axis measured again
// after unmeasured_s without a measurement, the move since it was last measured over that
// whole time.
float observed_velocity(float next_m, float last_m, float measured_m, bool constrained,
                        float unmeasured_s, float dt_s) {
  if (constrained && unmeasured_s > 0.0f) return (next_m - measured_m) / (unmeasured_s + dt_s);
  return (next_m - last_m) / dt_s;
}
// Stands in for a scan that cannot be used.
constexpr Scan kEmptyScan{};
}  // namespace

OrthoSlam::OrthoSlam(PointScratch points, const SlamParams& params)
    : params_(params), points_(points) {}

void OrthoSlam::reset(Pose2 start) {
  pose_ = start;
  vx_mps_ = 0.0f;
  vy_mps_ = 0.0f;
  has_last_ = false;
  confirm_next_update_ = false;
  unmeasured_x_s_ = 0.0f;
  unmeasured_y_s_ = 0.0f;
  measured_x_m_ = start.x_m;
  measured_y_m_ = start.y_m;
  var_x_m2_ = 0.0f;
  var_y_m2_ = 0.0f;
  keyframes_.clear();
  measured_seq_x_ = 0;
  measured_seq_y_ = 0;
  pins_.reset();
  loop_x_.reset();
  loop_y_.reset();
  loops_closed_ = 0;
  backcorrections_ = 0;
  map_.clear();
}

bool OrthoSlam::jump_onto_old_lines(Axis line_axis, float measured_m, float predicted_m, float along_m,
                                    AxisCorrection& out) const {
  const float jump_m = measured_m - predicted_m;
  if (keyframes_.empty() || !(fabsf(jump_m) >= params_.backcorrect_min_jump_m)) return false;
  // The map lines the measurement rests on: the chain is pinned at the newest of them.
  const SupportAnchor a = newest_support_anchor(line_axis, measured_m, params_.mode_window_m, along_m,
                                                params_.match_min_overlap_m, ortho_, map_, keyframes_);
  if (!a.found || keyframes_.newest_seq() - a.seq < params_.loop_min_age_keyframes) return false;
  out.world_x = line_axis == Axis::kY;
  out.correction_m = jump_m;
  // The axis was trustworthy up to its last measured keyframe before this dead-reckoned
  // stretch: the drift the jump shows is this stretch's (what went before was consistent
  // with the map), so the chain is pinned there when that is newer than the old lines.
  const uint32_t trusted = out.world_x ? measured_seq_x_ : measured_seq_y_;
  out.from_seq = trusted > a.seq ? trusted : a.seq;
  out.from_seq = pins_.spread_from(out.world_x, out.from_seq);
  out.from_var_m2 = keyframes_.variance_at(out.from_seq, out.world_x);
  return true;
}

StepResult OrthoSlam::step(const Scan& scan, float yaw_rad, uint32_t now_ms, bool update_map) {
  return run_step(scan, yaw_rad, now_ms, update_map, nullptr);
}

StepResult OrthoSlam::step(const Scan& scan, float yaw_rad, uint32_t now_ms, bool update_map,
                           const MotionPrior& prior) {
  return run_step(scan, yaw_rad, now_ms, update_map, &prior);
}

StepResult OrthoSlam::run_step(const Scan& scan, float yaw_rad, uint32_t now_ms, bool update_map,
                               const MotionPrior* prior) {
  StepResult r;

  // The first scan after reset() is taken at the given start pose: both axes are known.
  const bool first_step = !has_last_;

  // Time since the last scan (wrap-safe difference of the millisecond clock; a difference
  // above 2^31 ms means the clock went backwards).
  float dt_s = 0.0f;
  if (has_last_) {
    const uint32_t diff_ms = static_cast<uint32_t>(now_ms - last_ms_);
    if (diff_ms < kBackwardsMs) dt_s = static_cast<float>(diff_ms) * kSecondsPerMillisecond;
    if (dt_s > params_.max_step_dt_s) dt_s = params_.max_step_dt_s;
  }

  // 2.-5.: points, clusters, lines, orthogonal lines. Without a usable heading the scan
  // cannot be placed: it is treated as empty (the pose follows its prediction).
  const bool yaw_ok = isfinite(yaw_rad);
  if (!yaw_ok) yaw_rad = pose_.yaw_rad;
  const PreprocessStats pre = preprocess(yaw_ok ? scan : kEmptyScan, yaw_rad, params_, points_);
  const ClusterStats cl = cluster_points(points_, params_, clusters_, fabsf(scan.angle_step_rad));
  const SplitMergeStats sm = split_and_merge(points_, clusters_, params_, lines_);
  const float reach_m = static_cast<float>(scan.range_max_mm) * kMetresPerMillimetre;
  const OrthoFitStats of = orthogonal_fit(points_, lines_, params_, ortho_, reach_m > 0.0f ? reach_m : INFINITY,
                                          fabsf(scan.angle_step_rad));
  r.valid_points = pre.valid_points;
  r.dropped_points = yaw_ok ? pre.dropped_points : scan.count;
  r.yaw_rejected = !yaw_ok;
  r.clusters = cl.clusters;
  r.lines_extracted = sm.lines;
  r.lines_orthogonal = of.kept;
  r.lines_off_axis = of.off_axis;
  r.scratch_full = pre.truncated || cl.full || sm.full || sm.stack_exhausted;

  // 6. Prediction, then one measurement per axis against the whole map. With a motion
  // prior the prediction is the prior on each axis it measured and the search there is
  // centred on it (the prior's own error bounds it); elsewhere it is the internal prediction
  // and the search is centred on the last pose (the vehicle's speed bounds it).
  const bool prior_finite = prior != nullptr && (!prior->x_valid || isfinite(prior->dx_m)) &&
                            (!prior->y_valid || isfinite(prior->dy_m));
  const bool use_prior = prior_finite && !first_step && (prior->x_valid || prior->y_valid);
  // Per axis: the prior where it measured that axis, the internal prediction elsewhere.
  const bool prior_x = use_prior && prior->x_valid;
  const bool prior_y = use_prior && prior->y_valid;
  r.prior_used = use_prior;
  r.prior_rejected = prior != nullptr && !prior_finite;
  Pose2 predicted = pose_;
  if (params_.prediction == Prediction::kConstantVelocity) {
    predicted.x_m += vx_mps_ * dt_s;
    predicted.y_m += vy_mps_ * dt_s;
  }
  if (prior_x) predicted.x_m = pose_.x_m + prior->dx_m;
  if (prior_y) predicted.y_m = pose_.y_m + prior->dy_m;
  auto axis_bound = [&](float unmeasured_s, bool with_prior, float prior_move_m) {
    const float own_m = with_prior ? params_.motion_prior_error_per_m * fabsf(prior_move_m)
                                   : params_.max_speed_mps * dt_s;
    const float b = own_m + params_.match_margin_m + params_.unmeasured_growth_mps * (unmeasured_s + dt_s);
    return b > params_.max_search_m ? params_.max_search_m : b;
  };

  AxisQuery qy;  // lines parallel to x measure y
  qy.line_axis = Axis::kX;
  qy.last_across_m = prior_y ? predicted.y_m : pose_.y_m;
  qy.predicted_across_m = predicted.y_m;
  qy.predicted_along_m = predicted.x_m;
  qy.bound_m = axis_bound(unmeasured_y_s_, prior_y, prior_y ? prior->dy_m : 0.0f);
  const AxisEstimate ey = estimate_axis(qy, ortho_, map_.data(), map_.size(), params_, candidates_);
  AxisQuery qx;  // lines parallel to y measure x
  qx.line_axis = Axis::kY;
  qx.last_across_m = prior_x ? predicted.x_m : pose_.x_m;
  qx.predicted_across_m = predicted.x_m;
  qx.predicted_along_m = predicted.y_m;
  qx.bound_m = axis_bound(unmeasured_x_s_, prior_x, prior_x ? prior->dx_m : 0.0f);
  const AxisEstimate ex = estimate_axis(qx, ortho_, map_.data(), map_.size(), params_, candidates_);
  r.scratch_full = r.scratch_full || ex.candidates_full || ey.candidates_full;

  Pose2 next;
  next.x_m = ex.position_m;  // the prediction when not constrained
  next.y_m = ey.position_m;
  next.yaw_rad = yaw_rad;
  if (has_last_ && dt_s > 0.0f) {
    // Only measured axes teach the velocity; an unmeasured one keeps its velocity (and so
    // its constant-velocity prediction).
    const float g = params_.velocity_gain;
    const float vmax = params_.max_speed_mps;
    // A fix by wall ends alone moves the pose but does not teach the velocity.
    // With a prior an unmeasured axis moved by the prior, which teaches it too (a later
    // step without a prior goes on from there).
    // An axis measured again after a stretch of prediction learns the mean velocity since
    // its last measurement: the step's jump is the prediction's error gathered over the
    // whole stretch, and taken as one step's motion it would become a velocity of several
    // tenths of a m/s (a 0.17 m correction after 6 s became 0.74 m/s in the office
    // mission), which the constant-velocity prediction then flies on.
    if ((ex.constrained && !ex.ends_only) || (prior_x && !ex.constrained)) {
      vx_mps_ = clamp_speed(vx_mps_ + g * (observed_velocity(next.x_m, pose_.x_m, measured_x_m_, ex.constrained,
                                                             unmeasured_x_s_, dt_s) - vx_mps_), vmax);
    }
    if ((ey.constrained && !ey.ends_only) || (prior_y && !ey.constrained)) {
      vy_mps_ = clamp_speed(vy_mps_ + g * (observed_velocity(next.y_m, pose_.y_m, measured_y_m_, ey.constrained,
                                                             unmeasured_y_s_, dt_s) - vy_mps_), vmax);
    }
  }
  // Uncertainty gathered this step per axis (keyframes.h): little while measured against
  // the map, much while dead-reckoned; a jump onto old lines is the prediction's error, so
  // that step's link counts as a prediction.
  const bool loops = params_.loop_closing && !first_step;
  // A jump onto old lines (an axis measured again after drift, within the normal search).
  AxisCorrection jump_x, jump_y;
  const bool jumped_x = loops && ex.constrained &&
                        jump_onto_old_lines(Axis::kY, ex.position_m, predicted.x_m, predicted.y_m, jump_x);
  const bool jumped_y = loops && ey.constrained &&
                        jump_onto_old_lines(Axis::kX, ey.position_m, predicted.y_m, predicted.x_m, jump_y);
  // A map update's measurement that rests on old lines only ties the pose there to the old
  // map (slam_params.h loop_pin_at_old_lines): a later loop is spread only after it.
  auto on_old_lines = [&](const AxisEstimate& e, Axis line_axis, float along_m) {
    if (!(loops && update_map && params_.loop_pin_at_old_lines && e.constrained && !keyframes_.empty())) return false;
    const SupportAnchor a = newest_support_anchor(line_axis, e.position_m, params_.mode_window_m, along_m,
                                                  params_.match_min_overlap_m, ortho_, map_, keyframes_);
    return a.found && keyframes_.newest_seq() - a.seq >= params_.loop_min_age_keyframes;
  };
  const bool tied_x = on_old_lines(ex, Axis::kY, predicted.y_m);
  const bool tied_y = on_old_lines(ey, Axis::kX, predicted.x_m);
  // The rate at which each axis's error grew this step [m/s] (a random walk: variance
  // rate^2 x dt): measured against the map, little; moved by a motion prior, the prior's
  // error share of its move; otherwise the prediction's: a constant-velocity one drifts by
  // about unmeasured_growth_mps, a zero-motion one by up to the vehicle's speed.
  auto growth_mps = [&](bool measured, bool with_prior, float prior_move_m) {
    if (measured) return params_.keyframe_measured_growth_mps;
    if (with_prior && dt_s > 0.0f) return params_.motion_prior_error_per_m * fabsf(prior_move_m) / dt_s;
    return params_.prediction == Prediction::kZeroMotion ? params_.max_speed_mps : params_.unmeasured_growth_mps;
  };
  const float rate_x = growth_mps(ex.constrained && !jumped_x, prior_x, prior_x ? prior->dx_m : 0.0f);
  const float rate_y = growth_mps(ey.constrained && !jumped_y, prior_y, prior_y ? prior->dy_m : 0.0f);
  var_x_m2_ += rate_x * rate_x * dt_s;
  var_y_m2_ += rate_y * rate_y * dt_s;
  jump_x.now_var_m2 = var_x_m2_;
  jump_y.now_var_m2 = var_y_m2_;

  if (ex.constrained) measured_x_m_ = next.x_m;
  if (ey.constrained) measured_y_m_ = next.y_m;
  unmeasured_x_s_ = ex.constrained ? 0.0f : unmeasured_x_s_ + dt_s;
  unmeasured_y_s_ = ey.constrained ? 0.0f : unmeasured_y_s_ + dt_s;
  pose_ = next;
  last_ms_ = now_ms;
  has_last_ = true;

  r.pose = pose_;
  r.x_constrained = ex.constrained;
  r.y_constrained = ey.constrained;
  r.matched_x = ex.matched_lines;
  r.matched_y = ey.matched_lines;
  r.support_x_m = ex.support_m;
  r.support_y_m = ey.support_m;
  r.end_candidates_x = ex.end_candidates;
  r.end_candidates_y = ey.end_candidates;

  // 7. Map update: the scan's lines placed by the estimated pose, after the loop closing.
  const bool correcting = jumped_x || jumped_y;
  if (update_map || correcting) map_.begin_update();
  if (jumped_x) {
    r.lines_backcorrected = static_cast<uint16_t>(r.lines_backcorrected + back_correct(jump_x, keyframes_, map_));
    r.backcorrected_x = true;
    r.correction_x_m = jump_x.correction_m;
    ++backcorrections_;
  }
  if (jumped_y) {
    r.lines_backcorrected = static_cast<uint16_t>(r.lines_backcorrected + back_correct(jump_y, keyframes_, map_));
    r.backcorrected_y = true;
    r.correction_y_m = jump_y.correction_m;
    ++backcorrections_;
  }
  if (update_map && loops && !keyframes_.empty()) {
    // The wide search over the old part of the map, per axis (not on an axis that has just
    // jumped onto old lines: that loop is closed).
    for (uint8_t a = 0; a < 2; ++a) {
      const bool world_x = a == 0;
      if (world_x ? jumped_x : jumped_y) continue;
      LoopQuery q;
      q.line_axis = world_x ? Axis::kY : Axis::kX;
      q.across_m = world_x ? pose_.x_m : pose_.y_m;
      q.along_m = world_x ? pose_.y_m : pose_.x_m;
      LoopMatch m = search_loop(q, ortho_, map_, keyframes_, params_, candidates_);
      r.scratch_full = r.scratch_full || m.candidates_full;
      gate_by_drift(m, world_x, world_x ? var_x_m2_ : var_y_m2_, keyframes_, params_);
      (world_x ? r.loop_match_x : r.loop_match_y) = m;
      if (!(world_x ? loop_x_ : loop_y_).confirm(m, params_)) continue;
      // Pinned at the old lines' keyframe, or where this axis was last tied to the old map.
      const AxisCorrection c = loop_correction(m, world_x, world_x ? var_x_m2_ : var_y_m2_, keyframes_, pins_);
      r.lines_backcorrected = static_cast<uint16_t>(r.lines_backcorrected + back_correct(c, keyframes_, map_));
      // The current pose is pinned to the old lines: it moves by all of it.
      if (world_x) {
        pose_.x_m += c.correction_m;
        measured_x_m_ = pose_.x_m;
        unmeasured_x_s_ = 0.0f;
        r.loop_x = true;
        r.correction_x_m = c.correction_m;
      } else {
        pose_.y_m += c.correction_m;
        measured_y_m_ = pose_.y_m;
        unmeasured_y_s_ = 0.0f;
        r.loop_y = true;
        r.correction_y_m = c.correction_m;
      }
      ++loops_closed_;
    }
    r.pose = pose_;
  }
  if (!update_map && correcting) {
    (void)map_.optimise(params_);
    r.map_corrected = true;
  }
  if (update_map) {
    // The keyframe of this update: the lines it adds are anchored to it.
    uint16_t anchor = 0;
    if (params_.loop_closing) {
      const uint32_t seq = keyframes_.push(pose_.x_m, pose_.y_m, var_x_m2_, var_y_m2_);
      anchor = static_cast<uint16_t>(seq);
      if (unmeasured_x_s_ == 0.0f) measured_seq_x_ = seq;
      if (unmeasured_y_s_ == 0.0f) measured_seq_y_ = seq;
      // This keyframe holds a pose put on the old lines (a loop closed at this update, or
      // the measurement rested on old lines only).
      if ((r.loop_x && params_.loop_pin_at_last_closure) || tied_x) pins_.tie(true, seq);
      if ((r.loop_y && params_.loop_pin_at_last_closure) || tied_y) pins_.tie(false, seq);
    }
    for (const OrthoLine& o : ortho_) {
      MapLine m;
      m.axis = o.axis;
      const float across = o.axis == Axis::kX ? pose_.y_m : pose_.x_m;
      const float along = o.axis == Axis::kX ? pose_.x_m : pose_.y_m;
      m.offset_m = o.offset_m + across;
      m.from_m = o.from_m + along;
      m.to_m = o.to_m + along;
      m.points = o.points;
      m.keyframe = anchor;
      // Along an X line runs x: its extent is known only when x was measured (or at the
      // start, where the pose is given). Its wall ends are kept only then: an end placed by
      // a prediction would later pull the pose to the prediction's error.
      const bool along_measured = first_step || (o.axis == Axis::kX ? ex.constrained : ey.constrained);
      m.wall_ends = along_measured ? o.wall_ends : 0;
      switch (map_.integrate(m, params_, along_measured || params_.extend_when_unmeasured)) {
        case Integration::kMerged: ++r.lines_merged; break;
        case Integration::kAdded: ++r.lines_added; break;
        case Integration::kDroppedFull: ++r.lines_dropped_full; break;
        case Integration::kDroppedInvalid: break;
      }
    }
    if (confirm_next_update_) {
      r.lines_pruned = remove_seen_through(map_, points_, pose_.x_m, pose_.y_m, params_);
      confirm_next_update_ = false;
    }
    r.lines_optimised = map_.optimise(params_);
    r.map_updated = true;
  }
  r.map_lines = map_.size();
  r.map_full = map_.full();
  return r;
}

}  // namespace icam::slam
