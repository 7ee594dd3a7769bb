// Laser odometry by point-to-line ICP: the vehicle's displacement since the previous scan,
// from the scans alone, as OrthoSlam::step's MotionPrior (ScanTranslation-compatible, per
// world axis). The alternative to scan_translation.h's per-axis histograms, whose faults
// on ACES (rig/replay/README.md) are the ones this design answers:
// - Point-to-line residuals (the reference's surface normal at each match): a point on a
//   wall seen at a grazing angle slides along that wall with the vehicle and says nothing
//   about the motion along it; its residual across the wall is zero whatever the along
//   motion, so it neither biases the answer short nor reverses it.
// - Points out to the sensor's reach (40 m): the far end of a corridor, 14-35 m away, is
//   what measures the motion along it.
// - The reference is a keyframe (replaced when the vehicle has moved or turned enough, or
//   fewer of the scan's points match it), not the previous scan: over a slow or stopped
//   stretch each scan is compared with the same reference, so per-scan errors do not add up.
// - Per-axis observability from the information matrix (sum of w n n^T over the matches):
//   an axis whose marginal information is small (a corridor with nothing across it in
//   view) is reported unmeasured, not guessed; as scan_translation does, it may coast on the
//   velocity last measured on it for a short while (coast_s).
// The solve has 3 degrees of freedom: the translation and a small rotation refinement of
// the heading estimator's yaw. Without the rotation a 1 deg error between the keyframe's and
// the scan's heading turns a wall 20 m ahead by 0.35 m, which the translation would absorb;
// the refinement is not reported (the SLAM keeps the heading estimator's yaw), and a prior
// keeps it small.
// Correspondences by projection: a point's bearing in the keyframe gives the beam it falls
// on; the nearest of a few beams around it is the match (O(points x beams searched)).
#pragma once
#include <stdint.h>

#include "target/slam/point2.h"
#include "target/slam/scan.h"
#include "target/slam/scan_points.h"
#include "target/slam/scan_translation.h"
#include "target/slam/slam_params.h"

namespace icam::slam {

struct ScanIcpParams {
  // Points beyond this range are not used [m], 1 .. 80. The SICK's no-return (>= 49.9 m)
  // is an error code already; the far end of a long corridor is what measures its length.
  float max_range_m = 40.0f;
  // The reference normal at a point: the least-squares line through it and its neighbours
  // this many beams away on each side, 1 .. 5; a neighbour counts when it is no farther from
  // the point than neighbour_gap_m per beam [m], 0.05 .. 1, or than a surface seen at
  // grazing_incidence_rad [rad], 2 .. 30 deg, would put it (far beams on a wall along the
  // view land far apart: that wall is still a line, and its normal is what removes its
  // grazing bias). A fit whose spread across the line exceeds max_line_rms_m [m],
  // 0.005 .. 0.2, is a corner or clutter: no normal, not matched.
  uint8_t normal_beams = 2;
  float neighbour_gap_m = 0.3f;
  float grazing_incidence_rad = deg_to_rad(10.0f);
  float max_line_rms_m = 0.03f;
  // A point with no line through it (clutter, a corner, a far surface too rough or too
  // sparse for a line) is matched along its reference beam instead: its normal is the ray's
  // direction, and the residual is the range difference, which moving along the ray changes
  // one for one while its position across the ray is only known to the beam's width. Its
  // weight relative to a point on a line, 0 .. 1 (0: such points are not used). The far end
  // of a corridor is often such points (a door, a person, clutter at 15-20 m).
  float ray_weight = 1.0f;
  // Only where the surface faces the ray: its incidence (from the neighbouring beams'
  // ranges, dr/dbeam = r tan(incidence)) at most this [rad], 5 .. 80 deg. A lateral move d
  // changes the range by d tan(incidence), which the ray's residual takes for a move along
  // the ray; and on a wall seen at a grazing angle the points lie at fixed bearings and move
  // with the vehicle, which read along the ray is zero motion (the histograms' bias). A
  // single return with no neighbour cannot be judged and is not used. 80 deg: the
  // complement of grazing_incidence_rad, where neighbouring beams on a wall land too far
  // apart for the line fit; a point seen flatter than that is used in neither form. (ACES,
  // no odometry, relations <= 2 s: 30 / 45 / 60 / 80 deg 0.059 / 0.056 / 0.055 / 0.052 m: the
  // rough surfaces seen obliquely help more than the lateral error costs.)
  float ray_max_incidence_rad = deg_to_rad(80.0f);
  // Correspondence search: this many beams either side of the projected beam, 1 .. 10.
  uint8_t search_beams = 3;
  // A match's distance across the reference line is gated, starting at gate_start_m and
  // shrinking by gate_shrink per iteration to gate_end_m [m]: 0.05 .. 2, 0.01 .. 1, 0.1 .. 1
  // (wide at first for the prediction's error, tight at the end so outliers do not pull).
  float gate_start_m = 0.5f;
  float gate_end_m = 0.1f;
  float gate_shrink = 0.6f;
  // And its distance to the reference point (along the line too) [m], 0.1 .. 5: far beams
  // are up to range x beam step apart; a match farther than this is not the same surface.
  float max_pair_m = 1.0f;
  // A point's own surface direction must be within this of the reference normal's line
  // [rad], 5 .. 90 deg (90: off): a point on the wall across a corner is not that wall.
  float max_normal_angle_rad = deg_to_rad(30.0f);
  // Robust (Cauchy) weight 1 / (1 + (r / robust_scale_m)^2) on the residual r [m], 0.005 .. 0.5.
  float robust_scale_m = 0.05f;
  // Gauss-Newton iterations at most, 1 .. 50; stop when the update is below both
  // converged_m [m], 1e-5 .. 0.01, and converged_rad [rad], 1e-6 .. 0.01.
  uint8_t max_iterations = 20;
  float converged_m = 1e-4f;
  float converged_rad = 1e-4f;
  // Priors of the solve, in the information's units (matched points squarely facing the
  // axis): translation_prior_points, 0 .. 100, on each axis towards the prediction (keeps an
  // unobservable axis where it was predicted instead of letting noise move it); and
  // rotation_prior_points_per_rad2 [1/rad^2], 0 .. 1e7, on the rotation towards the heading
  // estimator's (a 1 deg refinement costs as much as 1e5 x (0.0175)^2 = 30 points' metre^2).
  float translation_prior_points = 1.0f;
  float rotation_prior_points_per_rad2 = 1.0f;
  // The rotation refinement is bounded [rad], 0 .. 10 deg (0: a 2-DOF solve).
  float max_rotation_rad = deg_to_rad(3.0f);
  // An axis is measured when its marginal information (the 3x3 information matrix's Schur
  // complement, the rotation and the other axis eliminated; robust weights x squared normal
  // component, in matched points squarely facing the axis) is at least this, 1 .. 500.
  float min_axis_information = 8.0f;
  // A scan needs at least this many matches, 3 .. 500, and this share of its points matched,
  // 0 .. 1, for any measurement.
  uint16_t min_matches = 30;
  float min_match_share = 0.3f;
  // The displacement is bounded by max_speed_mps [m/s of time since the previous scan],
  // 0.1 .. 5, plus search_margin_m [m], 0 .. 1; beyond it on an axis: not a measurement.
  float max_speed_mps = 1.0f;
  float search_margin_m = 0.1f;
  // The current scan becomes the reference (keyframe) when the vehicle is this far from the
  // keyframe [m], 0.05 .. 10, has turned this much since it [rad], 1 .. 90 deg, or fewer
  // than this share of the scan's points matched it, 0 .. 1; and after a failed match.
  float keyframe_distance_m = 0.5f;
  float keyframe_turn_rad = deg_to_rad(15.0f);
  float keyframe_match_share = 0.6f;
  // An unmeasured axis reports the velocity last measured on it for up to this long after
  // that measurement [s], 0 .. 10 (0: never), as ScanTranslationParams::coast_s.
  float coast_s = 2.0f;
  // The velocity (coasting and the next scan's starting guess) is low-passed with this gain
  // per measurement, 0.05 .. 1 (1: the last measurement alone): one scan's move is known to
  // ~1 cm, 0.06 m/s at 6 scans/s, while the vehicle's speed changes over seconds. A
  // measurement after coasting teaches the mean velocity since the last measurement (the
  // move from there over the whole stretch), not the step's jump: that jump is the
  // coasting's error gathered over the stretch (as OrthoSlam's measurement gap).
  float velocity_gain = 0.3f;
};

// A keyframe beam: its point (world orientation, centred on the keyframe's vehicle position)
// and the surface's unit normal there.
struct IcpReferencePoint {
  Point2 p;
  Point2 normal;
  bool valid = false;       // a measurement within max_range_m
  bool has_normal = false;  // on a line
  bool ray_normal = false;  // not on a line: the normal is the ray's direction (ray_weight)
};

// Caller-owned storage for the keyframe's beams (kept between scans, unlike PointScratch).
struct IcpReferenceScratch {
  IcpReferencePoint* beams = nullptr;
  uint16_t capacity = 0;
};

template <uint16_t Capacity>
struct IcpReferenceStorage {
  static_assert(Capacity > 0, "a reference holds at least one beam");
  IcpReferencePoint beams[Capacity] = {};
  IcpReferenceScratch scratch() { return IcpReferenceScratch{beams, Capacity}; }
};

enum class IcpStatus : uint8_t {
  kMatched,          // the solve ran (each axis valid or not by its information)
  kFirstScan,        // no reference yet (after reset()): this scan became it
  kTooFewMatches,    // below min_matches / min_match_share: no measurement, new keyframe
  kInvalidScan,      // no ranges, no beams, a zero beam step or a non-finite yaw: nothing done, reset
};

struct ScanIcpResult {
  ScanTranslation translation;  // per world axis, as ScanTranslationTracker::measure
  IcpStatus status = IcpStatus::kInvalidScan;
  uint16_t points = 0;          // of this scan used (valid, within range)
  uint16_t matches = 0;         // at the last iteration
  uint8_t iterations = 0;
  float information_x = 0.0f;   // marginal information per axis (min_axis_information)
  float information_y = 0.0f;
  float rotation_rad = 0.0f;    // the rotation refinement found (not applied to the yaw)
  float start_yaw_rad = 0.0f;   // the yaw the refinement is relative to (yaw_rad or other_yaw_rad)
  bool keyframe_replaced = false;
  bool truncated = false;       // the scan had more values than a buffer holds (rest dropped)
  bool beyond_bound_x = false;  // a solution beyond the speed bound, refused on that axis
  bool beyond_bound_y = false;
};

class ScanIcpTracker {
 public:
  // points: this scan's points (used only inside measure()); reference: the keyframe's
  // beams, kept between calls.
  ScanIcpTracker(PointScratch points, IcpReferenceScratch reference, const ScanIcpParams& params = ScanIcpParams{});
  // Forgets the keyframe and the velocities.
  void reset();
  // The displacement since the previous scan; yaw_rad: the scan's heading (world frame),
  // now_ms: its time (bounds the search and the coasting). guess (optional): a coarse
  // displacement since the previous scan from a method that searches the whole speed bound
  // (scan_translation.h's histograms), the starting point on each axis it measured (not
  // coasted) as a second start beside the velocity prediction: ICP converges only within
  // its gate of the answer, and keyframes 1 m apart (the Radish logs) or a sudden stop are
  // beyond it; the histograms themselves are biased by grazing walls, so the start whose
  // solution matches better (more inlier weight at the final gate) is kept.
  // other_yaw_rad (optional): a second start in rotation, used when it is more than half
  // the refinement's bound from yaw_rad (a turn measured otherwise that the refinement could
  // not reach); the start whose solution matches better is kept, and the result's
  // start_yaw_rad says which the refinement is relative to (and the yaw a keyframe taken now
  // has).
  ScanIcpResult measure(const Scan& scan, float yaw_rad, uint32_t now_ms, const ScanTranslation* guess = nullptr,
                        const float* other_yaw_rad = nullptr);

  // The keyframe turned by delta_rad about its own position: for a caller that knows the
  // yaw of the scan that just became the keyframe better after measure() (rig/replay fuses
  // the refined rotation with the heading's measurement), so that the next scans' rotation
  // refinements are relative to that yaw. Nothing without a keyframe.
  void turn_keyframe(float delta_rad);

  const ScanIcpParams& params() const { return params_; }
  uint32_t keyframes() const { return keyframes_; }  // keyframes taken since construction

 private:
  struct Solve {
    float tx_m, ty_m, rot_rad;
    float information[3][3];  // of the matches only (no priors)
    uint16_t matches;
    uint8_t iterations;
    float inlier_weight;  // sum of the robust weights at the last iteration
  };
  // This scan's beams into points_, beam i at index i (a non-finite x: no point there).
  uint16_t fill_points(const Scan& scan, float yaw_rad, bool& truncated);
  void take_keyframe(const Scan& scan, float yaw_rad);
  Solve solve(float tx_m, float ty_m) const;
  // The surface direction at this scan's point i (unit), false where it has no neighbours
  // on the same surface.
  bool point_direction(uint16_t i, Point2& direction) const;

  ScanIcpParams params_;
  ScanPoints points_;
  IcpReferenceScratch reference_;
  float scan_step_rad_ = 0.0f;  // this scan's beam step (same_surface)
  // The keyframe: its beams' geometry and heading, and the vehicle's position relative to it.
  bool has_keyframe_ = false;
  uint16_t ref_count_ = 0;
  float ref_first_rad_ = 0.0f;  // world bearing of the keyframe's beam 0
  float ref_step_rad_ = 0.0f;
  float ref_yaw_rad_ = 0.0f;
  float pos_m_[2] = {0.0f, 0.0f};  // the previous scan's position in the keyframe's frame
  uint32_t previous_ms_ = 0;
  float velocity_mps_[2] = {0.0f, 0.0f};
  float since_measured_s_[2] = {0.0f, 0.0f};
  float measured_pos_m_[2] = {0.0f, 0.0f};  // the position at the last measurement (keyframe frame)
  bool have_velocity_[2] = {false, false};
  uint32_t keyframes_ = 0;
};

// A tracker with buffers of its own (tests, rig/replay).
template <uint16_t Capacity = kFullScanPoints>
class StandaloneScanIcpTracker : private PointStorage<Capacity>,
                                 private IcpReferenceStorage<Capacity>,
                                 public ScanIcpTracker {
 public:
  explicit StandaloneScanIcpTracker(const ScanIcpParams& params = ScanIcpParams{})
      : PointStorage<Capacity>(),
        IcpReferenceStorage<Capacity>(),
        ScanIcpTracker(PointStorage<Capacity>::scratch(), IcpReferenceStorage<Capacity>::scratch(), params) {}
  StandaloneScanIcpTracker(const StandaloneScanIcpTracker&) = delete;
  StandaloneScanIcpTracker& operator=(const StandaloneScanIcpTracker&) = delete;
};

}  // namespace icam::slam
