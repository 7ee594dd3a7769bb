#include "target/slam/scan_icp.h"

#include <math.h>

#include <limits>

namespace icam::slam {
namespace {
constexpr float kMetresPerMillimetre = 0.001f;
constexpr float kSecondsPerMillisecond = 0.001f;
constexpr uint32_t kBackwardsMs = 0x80000000u;
constexpr float kPi = 3.14159265358979f;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();  // a beam without a point
// A line's spread can be judged from three points (through two it has none).
constexpr uint16_t kMinLinePoints = 3;

bool is_point(const Point2& p) { return isfinite(p.x_m); }

// Into [-pi, pi) (the headings are not wrapped and grow with every turn).
float wrap_pi(float a) {
  float w = fmodf(a + kPi, 2.0f * kPi);
  if (w < 0.0f) w += 2.0f * kPi;
  return w - kPi;
}

float clampf(float v, float lo, float hi) { return v < lo ? lo : (v > hi ? hi : v); }

// Spacing between neighbouring beams that still counts as one surface, per beam [m].
float surface_gap_m(const Point2& p, float step_rad, float neighbour_gap_m, float grazing_incidence_rad) {
  const float grazing_m = hypotf(p.x_m, p.y_m) * fabsf(step_rad) / sinf(grazing_incidence_rad);
  return neighbour_gap_m > grazing_m ? neighbour_gap_m : grazing_m;
}

// Solves the symmetric 3x3 system H x = b by Cramer's rule; false when singular.
bool solve3(const float h[3][3], const float b[3], float x[3]) {
  const float c00 = h[1][1] * h[2][2] - h[1][2] * h[2][1];
  const float c01 = h[1][2] * h[2][0] - h[1][0] * h[2][2];
  const float c02 = h[1][0] * h[2][1] - h[1][1] * h[2][0];
  const float det = h[0][0] * c00 + h[0][1] * c01 + h[0][2] * c02;
  if (!(fabsf(det) > 0.0f) || !isfinite(det)) return false;
  const float inv = 1.0f / det;
  x[0] = (b[0] * c00 + h[0][1] * (h[1][2] * b[2] - b[1] * h[2][2]) + h[0][2] * (b[1] * h[2][1] - h[1][1] * b[2])) * inv;
  x[1] = (h[0][0] * (b[1] * h[2][2] - h[1][2] * b[2]) + b[0] * c01 + h[0][2] * (h[1][0] * b[2] - b[1] * h[2][0])) * inv;
  x[2] = (h[0][0] * (h[1][1] * b[2] - b[1] * h[2][1]) + h[0][1] * (b[1] * h[2][0] - h[1][0] * b[2]) + b[0] * c02) * inv;
  return isfinite(x[0]) && isfinite(x[1]) && isfinite(x[2]);
}

// Information on axis a (0: x, 1: y) with the other axis and the rotation eliminated (Schur
// complement): what the matches say about a when the others are free.
float marginal_information(const float h[3][3], uint8_t a) {
  const uint8_t o = a == 0 ? 1 : 0;
  const float d00 = h[o][o], d01 = h[o][2], d11 = h[2][2];
  const float det = d00 * d11 - d01 * d01;
  const float ba0 = h[a][o], ba1 = h[a][2];
  if (!(det > 0.0f)) {
    // The other axis (or the rotation) is itself unconstrained: eliminate what can be.
    if (d11 > 0.0f) return h[a][a] - ba1 * ba1 / d11;
    return h[a][a];
  }
  // b^T D^-1 b with D^-1 = [d11 -d01; -d01 d00] / det.
  const float q = (ba0 * ba0 * d11 - 2.0f * ba0 * ba1 * d01 + ba1 * ba1 * d00) / det;
  return h[a][a] - q;
}
}  // namespace

ScanIcpTracker::ScanIcpTracker(PointScratch points, IcpReferenceScratch reference, const ScanIcpParams& params)
    : params_(params),
      points_(points),
      reference_(reference.beams == nullptr ? IcpReferenceScratch{} : reference) {}

void ScanIcpTracker::reset() {
  has_keyframe_ = false;
  pos_m_[0] = pos_m_[1] = 0.0f;
  for (uint8_t a = 0; a < 2; ++a) {
    measured_pos_m_[a] = 0.0f;
    have_velocity_[a] = false;
    velocity_mps_[a] = 0.0f;
    since_measured_s_[a] = 0.0f;
  }
}

uint16_t ScanIcpTracker::fill_points(const Scan& scan, float yaw_rad, bool& truncated) {
  points_.clear();
  uint16_t count = scan.count;
  const uint16_t capacity = static_cast<uint16_t>(points_.capacity() < reference_.capacity ? points_.capacity()
                                                                                          : reference_.capacity);
  if (count > capacity) {
    truncated = true;
    count = capacity;
  }
  uint16_t used = 0;
  for (uint16_t i = 0; i < count; ++i) {
    Point2 p{kNaN, kNaN};
    if (scan_value_valid(scan, i)) {
      const float r_m = static_cast<float>(scan.range_mm[i]) * kMetresPerMillimetre;
      if (r_m <= params_.max_range_m) {
        // World orientation, centred on the vehicle.
        const float a = yaw_rad + scan.angle_first_rad + static_cast<float>(i) * scan.angle_step_rad;
        p = Point2{r_m * cosf(a), r_m * sinf(a)};
        ++used;
      }
    }
    (void)points_.push_back(p);  // cannot fail: count <= capacity
  }
  scan_step_rad_ = scan.angle_step_rad;
  return used;
}

bool ScanIcpTracker::point_direction(uint16_t i, Point2& direction) const {
  const uint16_t n = static_cast<uint16_t>(points_.size());
  const uint16_t k = params_.normal_beams;
  const Point2& p = points_[i];
  const float gap_m = surface_gap_m(p, scan_step_rad_, params_.neighbour_gap_m, params_.grazing_incidence_rad) *
                      static_cast<float>(k);
  auto near = [&](uint16_t j) {
    const Point2& q = points_[j];
    return is_point(q) && hypotf(q.x_m - p.x_m, q.y_m - p.y_m) <= gap_m;
  };
  const uint16_t lo = i >= k && near(static_cast<uint16_t>(i - k)) ? static_cast<uint16_t>(i - k) : i;
  const uint16_t hi = i + k < n && near(static_cast<uint16_t>(i + k)) ? static_cast<uint16_t>(i + k) : i;
  if (lo == hi) return false;
  const float dx = points_[hi].x_m - points_[lo].x_m, dy = points_[hi].y_m - points_[lo].y_m;
  const float len = hypotf(dx, dy);
  if (!(len > 0.0f)) return false;
  direction = Point2{dx / len, dy / len};
  return true;
}

void ScanIcpTracker::take_keyframe(const Scan& scan, float yaw_rad) {
  // The scan's points (already in points_, beam-indexed) with a normal each from the
  // least-squares line through its neighbours on the same surface.
  const uint16_t n = static_cast<uint16_t>(points_.size());
  const int32_t k = params_.normal_beams;
  const float max_var = params_.max_line_rms_m * params_.max_line_rms_m;
  const float tan_ray_incidence = tanf(params_.ray_max_incidence_rad);
  for (uint16_t i = 0; i < n; ++i) {
    IcpReferencePoint& r = reference_.beams[i];
    r = IcpReferencePoint{};
    const Point2& p = points_[i];
    if (!is_point(p)) continue;
    r.p = p;
    r.valid = true;
    const float gap_m = surface_gap_m(p, scan.angle_step_rad, params_.neighbour_gap_m, params_.grazing_incidence_rad);
    float sx = 0.0f, sy = 0.0f;
    uint16_t m = 0;
    // Centred on the point: the sums stay small and float keeps its precision.
    float sxx = 0.0f, sxy = 0.0f, syy = 0.0f;
    bool left = false, right = false;
    for (int32_t j = static_cast<int32_t>(i) - k; j <= static_cast<int32_t>(i) + k; ++j) {
      if (j < 0 || j >= n) continue;
      const Point2& q = points_[j];
      if (!is_point(q)) continue;
      const float dx = q.x_m - p.x_m, dy = q.y_m - p.y_m;
      const int32_t beams = j > static_cast<int32_t>(i) ? j - static_cast<int32_t>(i) : static_cast<int32_t>(i) - j;
      if (hypotf(dx, dy) > gap_m * static_cast<float>(beams)) continue;
      left = left || j < static_cast<int32_t>(i);
      right = right || j > static_cast<int32_t>(i);
      sx += dx;
      sy += dy;
      sxx += dx * dx;
      sxy += dx * dy;
      syy += dy * dy;
      ++m;
    }
    // Not on a line (the checks below): matched along its ray if the surface faces it.
    const float range_m = hypotf(p.x_m, p.y_m);
    const uint16_t a = i > 0 && is_point(points_[i - 1]) ? static_cast<uint16_t>(i - 1) : i;
    const uint16_t b = i + 1 < n && is_point(points_[i + 1]) ? static_cast<uint16_t>(i + 1) : i;
    if (range_m > 0.0f && a != b) {
      const float dr_m = hypotf(points_[b].x_m, points_[b].y_m) - hypotf(points_[a].x_m, points_[a].y_m);
      const float across_m = range_m * fabsf(scan.angle_step_rad) * static_cast<float>(b - a);
      if (fabsf(dr_m) <= across_m * tan_ray_incidence) {
        r.normal = Point2{p.x_m / range_m, p.y_m / range_m};
        r.ray_normal = true;
      }
    }
    if (m < kMinLinePoints || !(left || right)) continue;
    const float inv_m = 1.0f / static_cast<float>(m);
    const float cxx = sxx * inv_m - sx * sx * inv_m * inv_m;
    const float cxy = sxy * inv_m - sx * sy * inv_m * inv_m;
    const float cyy = syy * inv_m - sy * sy * inv_m * inv_m;
    // Smallest eigenvalue of the covariance: the spread across the line.
    const float half_trace = 0.5f * (cxx + cyy);
    const float root = sqrtf(0.25f * (cxx - cyy) * (cxx - cyy) + cxy * cxy);
    const float lambda_min = half_trace - root;
    if (!(lambda_min <= max_var) || !(half_trace + root > 0.0f)) continue;
    // The line's direction is the large eigenvalue's eigenvector; the normal is across it.
    const float line_angle = 0.5f * atan2f(2.0f * cxy, cxx - cyy);
    r.normal = Point2{-sinf(line_angle), cosf(line_angle)};
    r.has_normal = true;
    r.ray_normal = false;
  }
  ref_count_ = n;
  ref_yaw_rad_ = yaw_rad;
  ref_first_rad_ = yaw_rad + scan.angle_first_rad;
  ref_step_rad_ = scan.angle_step_rad;
  pos_m_[0] = pos_m_[1] = 0.0f;
  has_keyframe_ = true;
  ++keyframes_;
}

ScanIcpTracker::Solve ScanIcpTracker::solve(float tx_m, float ty_m) const {
  Solve out{tx_m, ty_m, 0.0f, {}, 0, 0, 0.0f};
  const uint16_t n = static_cast<uint16_t>(points_.size());
  const int32_t window = params_.search_beams;
  const float mid_beam = 0.5f * static_cast<float>(ref_count_ - 1);
  const float mid_rad = ref_first_rad_ + mid_beam * ref_step_rad_;
  const float max_pair2 = params_.max_pair_m * params_.max_pair_m;
  const float sin_normal = sinf(params_.max_normal_angle_rad);
  const float robust2 = params_.robust_scale_m * params_.robust_scale_m;
  const bool rotate = params_.max_rotation_rad > 0.0f;
  const float prior_t = params_.translation_prior_points;
  const float prior_r = params_.rotation_prior_points_per_rad2;
  const bool use_rays = params_.ray_weight > 0.0f;
  float gate_m = params_.gate_start_m;
  for (uint8_t it = 0; it < params_.max_iterations; ++it) {
    const float c = cosf(out.rot_rad), s = sinf(out.rot_rad);
    float h[3][3] = {};
    float g[3] = {};
    uint16_t matches = 0;
    float weight_sum = 0.0f;
    for (uint16_t i = 0; i < n; ++i) {
      const Point2& p = points_[i];
      if (!is_point(p)) continue;
      // The point turned by the refinement (about this scan's vehicle position), then moved
      // into the keyframe's frame.
      const float rx = c * p.x_m - s * p.y_m, ry = s * p.x_m + c * p.y_m;
      const float qx = rx + out.tx_m, qy = ry + out.ty_m;
      const float beam_f = mid_beam + wrap_pi(atan2f(qy, qx) - mid_rad) / ref_step_rad_;
      if (!(beam_f > -static_cast<float>(window) - 1.0f && beam_f < static_cast<float>(ref_count_ + window))) continue;
      const int32_t centre = static_cast<int32_t>(lroundf(beam_f));
      int32_t best = -1;
      float best_d2 = max_pair2;
      for (int32_t j = centre - window; j <= centre + window; ++j) {
        if (j < 0 || j >= static_cast<int32_t>(ref_count_)) continue;
        const IcpReferencePoint& r = reference_.beams[j];
        if (!r.has_normal && !(use_rays && r.ray_normal)) continue;
        const float dx = qx - r.p.x_m, dy = qy - r.p.y_m;
        const float d2 = dx * dx + dy * dy;
        if (d2 < best_d2) {
          best_d2 = d2;
          best = j;
        }
      }
      if (best < 0) continue;
      const IcpReferencePoint& r = reference_.beams[best];
      const float res = r.normal.x_m * (qx - r.p.x_m) + r.normal.y_m * (qy - r.p.y_m);
      if (!(fabsf(res) <= gate_m)) continue;
      Point2 dir;
      // The point's own surface must run along the reference's line (|dir . normal| small).
      if (r.has_normal && point_direction(i, dir) && fabsf(dir.x_m * r.normal.x_m + dir.y_m * r.normal.y_m) > sin_normal) {
        continue;
      }
      const float w = (r.has_normal ? 1.0f : params_.ray_weight) / (1.0f + res * res / robust2);
      const float j3[3] = {r.normal.x_m, r.normal.y_m, rotate ? r.normal.y_m * rx - r.normal.x_m * ry : 0.0f};
      for (uint8_t a = 0; a < 3; ++a) {
        g[a] += w * j3[a] * res;
        for (uint8_t b = 0; b < 3; ++b) h[a][b] += w * j3[a] * j3[b];
      }
      ++matches;
      weight_sum += w;
    }
    for (uint8_t a = 0; a < 3; ++a)
      for (uint8_t b = 0; b < 3; ++b) out.information[a][b] = h[a][b];
    out.matches = matches;
    out.inlier_weight = weight_sum;
    out.iterations = static_cast<uint8_t>(it + 1);
    // Priors: towards the prediction on the translation, towards the heading estimator's
    // yaw on the rotation (a 2-DOF solve: the rotation pinned).
    h[0][0] += prior_t;
    h[1][1] += prior_t;
    g[0] += prior_t * (out.tx_m - tx_m);
    g[1] += prior_t * (out.ty_m - ty_m);
    if (rotate) {
      h[2][2] += prior_r;
      g[2] += prior_r * out.rot_rad;
    } else {
      h[0][2] = h[1][2] = h[2][0] = h[2][1] = 0.0f;
      h[2][2] = 1.0f;
      g[2] = 0.0f;
    }
    if (matches == 0) break;
    const float b[3] = {-g[0], -g[1], -g[2]};
    float step[3];
    if (!solve3(h, b, step)) break;
    out.tx_m += step[0];
    out.ty_m += step[1];
    out.rot_rad = clampf(out.rot_rad + step[2], -params_.max_rotation_rad, params_.max_rotation_rad);
    const bool at_final_gate = gate_m <= params_.gate_end_m;
    gate_m = gate_m * params_.gate_shrink;
    if (gate_m < params_.gate_end_m) gate_m = params_.gate_end_m;
    if (at_final_gate && fabsf(step[0]) < params_.converged_m && fabsf(step[1]) < params_.converged_m &&
        fabsf(step[2]) < params_.converged_rad) {
      break;
    }
  }
  return out;
}

void ScanIcpTracker::turn_keyframe(float delta_rad) {
  if (!has_keyframe_ || !isfinite(delta_rad)) return;
  const float c = cosf(delta_rad), s = sinf(delta_rad);
  for (uint16_t i = 0; i < ref_count_; ++i) {
    IcpReferencePoint& r = reference_.beams[i];
    if (!r.valid) continue;
    r.p = Point2{c * r.p.x_m - s * r.p.y_m, s * r.p.x_m + c * r.p.y_m};
    r.normal = Point2{c * r.normal.x_m - s * r.normal.y_m, s * r.normal.x_m + c * r.normal.y_m};
  }
  ref_yaw_rad_ += delta_rad;
  ref_first_rad_ += delta_rad;
}

ScanIcpResult ScanIcpTracker::measure(const Scan& scan, float yaw_in_rad, uint32_t now_ms, const ScanTranslation* guess,
                                     const float* other_yaw_rad) {
  float yaw_rad = yaw_in_rad;
  ScanIcpResult out;
  if (scan.range_mm == nullptr || scan.count == 0 || !(fabsf(scan.angle_step_rad) > 0.0f) ||
      !isfinite(scan.angle_step_rad) || !isfinite(scan.angle_first_rad) || !isfinite(yaw_rad) ||
      reference_.beams == nullptr || points_.capacity() == 0) {
    reset();  // the scan cannot be placed: the next one has nothing to compare with
    out.status = IcpStatus::kInvalidScan;
    return out;
  }
  bool truncated = false;
  out.points = fill_points(scan, yaw_rad, truncated);
  out.truncated = truncated;
  if (!has_keyframe_) {
    take_keyframe(scan, yaw_rad);
    previous_ms_ = now_ms;
    out.status = IcpStatus::kFirstScan;
    out.keyframe_replaced = true;
    return out;
  }
  const uint32_t diff_ms = static_cast<uint32_t>(now_ms - previous_ms_);
  const float dt_s = diff_ms < kBackwardsMs ? static_cast<float>(diff_ms) * kSecondsPerMillisecond : 0.0f;
  const float reach_m = params_.max_speed_mps * dt_s + params_.search_margin_m;
  // The prediction: the velocity last measured on each axis (within coast_s), else no move.
  float predicted[2];
  for (uint8_t a = 0; a < 2; ++a) {
    const bool fresh = have_velocity_[a] && since_measured_s_[a] + dt_s <= params_.coast_s;
    predicted[a] = pos_m_[a] + (fresh ? velocity_mps_[a] * dt_s : 0.0f);
  }
  Solve sol = solve(predicted[0], predicted[1]);
  if (guess != nullptr) {
    // The second start: the guess on each axis it measured, the prediction on the others.
    float start[2] = {predicted[0], predicted[1]};
    bool differs = false;
    for (uint8_t a = 0; a < 2; ++a) {
      const AxisTranslation& g = a == 0 ? guess->x : guess->y;
      if (!g.valid || g.coasted || !isfinite(g.move_m)) continue;
      start[a] = pos_m_[a] + g.move_m;
      differs = differs || fabsf(start[a] - predicted[a]) > params_.gate_end_m;
    }
    if (differs) {
      const Solve other = solve(start[0], start[1]);
      if (other.inlier_weight > sol.inlier_weight) sol = other;
    }
  }
  if (other_yaw_rad != nullptr && isfinite(*other_yaw_rad) &&
      fabsf(wrap_pi(*other_yaw_rad - yaw_rad)) > 0.5f * params_.max_rotation_rad) {
    // A second start in rotation (beyond the refinement's reach): the better match is kept.
    bool other_truncated = false;
    fill_points(scan, *other_yaw_rad, other_truncated);
    const Solve other = solve(predicted[0], predicted[1]);
    if (other.inlier_weight > sol.inlier_weight) {
      sol = other;
      yaw_rad = *other_yaw_rad;
    } else {
      fill_points(scan, yaw_rad, other_truncated);
    }
  }
  out.start_yaw_rad = yaw_rad;
  out.matches = sol.matches;
  out.iterations = sol.iterations;
  out.rotation_rad = sol.rot_rad;
  const bool enough = sol.matches >= params_.min_matches &&
                      static_cast<float>(sol.matches) >= params_.min_match_share * static_cast<float>(out.points);
  out.status = enough ? IcpStatus::kMatched : IcpStatus::kTooFewMatches;
  float info[3][3];
  for (uint8_t a = 0; a < 3; ++a)
    for (uint8_t b = 0; b < 3; ++b) info[a][b] = sol.information[a][b];
  if (params_.max_rotation_rad > 0.0f) info[2][2] += params_.rotation_prior_points_per_rad2;
  out.information_x = enough ? marginal_information(info, 0) : 0.0f;
  out.information_y = enough ? marginal_information(info, 1) : 0.0f;
  AxisTranslation* axes[2] = {&out.translation.x, &out.translation.y};
  const float solved[2] = {sol.tx_m, sol.ty_m};
  const float information[2] = {out.information_x, out.information_y};
  bool* beyond[2] = {&out.beyond_bound_x, &out.beyond_bound_y};
  bool lost_axis = false;
  for (uint8_t a = 0; a < 2; ++a) {
    AxisTranslation& t = *axes[a];
    t.points = sol.matches;
    t.quality = information[a];
    const float move_m = solved[a] - pos_m_[a];
    *beyond[a] = enough && fabsf(move_m) > reach_m;
    if (enough && information[a] >= params_.min_axis_information && !*beyond[a]) {
      t.valid = true;
      t.move_m = move_m;
      const float span_s = since_measured_s_[a] + dt_s;
      if (span_s > 0.0f) {
        // The mean velocity since the last measurement, bounded by the search's speed (the
        // margin over a short dt is no speed).
        const float vmax = params_.max_speed_mps;
        const float v = clampf((solved[a] - measured_pos_m_[a]) / span_s, -vmax, vmax);
        velocity_mps_[a] = have_velocity_[a] ? velocity_mps_[a] + params_.velocity_gain * (v - velocity_mps_[a]) : v;
        have_velocity_[a] = true;
      }
      since_measured_s_[a] = 0.0f;
      pos_m_[a] = solved[a];
      measured_pos_m_[a] = solved[a];
      continue;
    }
    since_measured_s_[a] += dt_s;
    if (have_velocity_[a] && since_measured_s_[a] <= params_.coast_s) {
      t.valid = true;
      t.coasted = true;
      t.move_m = velocity_mps_[a] * dt_s;
      pos_m_[a] += t.move_m;
    } else {
      lost_axis = true;  // what this tracker holds along a no longer matches what it said
    }
  }
  previous_ms_ = now_ms;
  // A new reference when this one is far, turned or poorly matched, or an axis is lost.
  const float share = out.points > 0 ? static_cast<float>(sol.matches) / static_cast<float>(out.points) : 0.0f;
  if (!enough || lost_axis || hypotf(pos_m_[0], pos_m_[1]) > params_.keyframe_distance_m ||
      fabsf(wrap_pi(yaw_rad - ref_yaw_rad_)) > params_.keyframe_turn_rad || share < params_.keyframe_match_share) {
    // Turned by the heading estimator's yaw, as the next scans' points are (not by the
    // refinement, which is not reported).
    // The last measured positions, moved into the new keyframe's frame.
    measured_pos_m_[0] -= pos_m_[0];
    measured_pos_m_[1] -= pos_m_[1];
    take_keyframe(scan, yaw_rad);
    out.keyframe_replaced = true;
  }
  return out;
}

}  // namespace icam::slam
