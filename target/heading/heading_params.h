// The heading estimator's parameter table (paper, section 3): every decision variable of the
// angular-histogram heading, with its unit, default and sensible range.
#pragma once
#include <stdint.h>

#include "target/slam/angles.h"

namespace icam::heading {

// Largest number of histogram bins over the 90 degrees of the folded histogram (0.25 deg bins).
constexpr uint16_t kMaxHistogramBins = 360;
// Slanted wall directions remembered (learned_directions in HeadingEstimator); when full, the
// one seen on the fewest scans gives way.
constexpr uint8_t kMaxSlantedDirections = 4;
// Bins of the scan-to-scan rotation histogram over 180 degrees (1 degree each; scan_rotation.h).
constexpr uint16_t kRotationBins = 180;

struct HeadingParams {
  // --- local surface direction (one per scan point) ---
  // Neighbours closer than this to the point enter its local line fit [m], 0.1 .. 1.0.
  // Long enough to average the range noise (sigma 10-30 mm), short enough to stay on one wall.
  float fit_radius_m = 0.30f;
  // At most this many neighbours on each side enter the fit (bounds the work per point), 2 .. 40.
  uint16_t fit_max_neighbours = 12;
  // Consecutive points farther apart than this belong to different surfaces [m] (the SLAM's q).
  float surface_gap_m = 0.30f;
  // A local fit needs at least this many points, 3 .. 20.
  uint16_t fit_min_points = 4;
  // A local fit needs at least this extent along its direction [m], 0.02 .. 0.5: on a shorter
  // baseline the range noise alone tilts the direction by tens of degrees.
  float fit_min_extent_m = 0.08f;
  // Fits less linear than this (1 - minor/major eigenvalue of the scatter) are corners or
  // clutter and are not counted, 0.5 .. 0.99.
  float fit_min_linearity = 0.90f;

  // --- folded angular histogram (the four walls' directions folded onto 0..90 deg) ---
  // Bin width [rad], 0.25 .. 2 deg. Sub-bin accuracy comes from the refinement below.
  float bin_width_rad = icam::slam::deg_to_rad(0.5f);
  // Half width of the box filter applied before the peak search [rad], 0 .. 3 deg: a noisy
  // peak spreads over several bins and one lucky bin must not win.
  float smooth_half_width_rad = icam::slam::deg_to_rad(1.5f);
  // Half width of the window around the peak whose weighted mean gives the heading [rad],
  // 1 .. 10 deg; about two standard deviations of the local directions' noise.
  float refine_half_width_rad = icam::slam::deg_to_rad(4.0f);
  // Times the refinement window is re-centred on its own mean, 1 .. 5.
  uint8_t refine_iterations = 3;

  // --- refinement over whole walls (wall_runs.h) ---
  // A point is on one of the peak's two wall orientations when its local direction is
  // within this of it [rad], 5 .. 30 deg (about three times the local directions' noise).
  float run_class_tolerance_rad = icam::slam::deg_to_rad(15.0f);
  // A fitted run counts only when its direction is within this of the peak [rad], 1 .. 10 deg.
  float run_max_deviation_rad = icam::slam::deg_to_rad(4.0f);
  // Second pass: only runs within this of the first weighted mean count [rad], 0.5 .. 4 deg.
  float run_inlier_rad = icam::slam::deg_to_rad(1.5f);
  // A run needs at least this many points to be fitted, 3 .. 50.
  uint16_t run_min_points = 8;
  // Floor of a run's residual spread in its weight [m], 0.001 .. 0.02: a run of a few
  // perfect points must not outweigh every other wall.
  float run_noise_floor_m = 0.005f;

  // --- continuity (the known initial heading, then the previous one) ---
  // The peak is searched within this distance of the previous heading [rad], 5 .. 45 deg.
  // At 5 Hz, 30 deg covers 150 deg/s; 45 deg means "anywhere" (the solution nearest the
  // previous heading across the 90 deg ambiguity).
  float max_yaw_change_rad = icam::slam::deg_to_rad(30.0f);
  // The peak is first searched within this distance of the prediction [rad], 2 .. 45 deg;
  // only when no acceptable peak lies there is the search widened to max_yaw_change_rad.
  // A building with some slanted walls has peaks 20-45 deg off the true one: near the
  // prediction the right peak wins even when a slanted one is stronger.
  float track_window_rad = icam::slam::deg_to_rad(10.0f);
  // A heading is accepted only with at least this much histogram weight in the refinement
  // window [m^3] (see SurfaceDirection::weight: metres of wall x straightness x the local
  // fits' n * extent^2; 2 is about a metre of wall 5 m away, a quarter metre at 1.5 m), 0.1 .. 5.
  float min_support = 2.0f;
  // ... and only if that window holds at least this fraction of all counted weight, 0 .. 1.
  // On real logs (ACES, MIT CSAIL) weak peaks below 0.3 are mostly clutter or slanted
  // walls, and accepting them costs far more than keeping the prediction.
  float min_quality = 0.30f;

  // --- a prediction from the vehicle's own motion (update(scan, yaw, kVehicleMotion)) ---
  // The wide search above exists for a prediction that is only the previous heading: a
  // fast turn moves the walls' peak far between scans. A prediction propagated by the
  // vehicle's own yaw (IMU) is off by no more than that sensor drifts since the last
  // measurement, so a peak beyond track_window_rad of it is a slanted wall, not the axes:
  // at the hall's 25 deg wall, alone in view during a turn on the spot, the wide search took
  // that wall for an axis and reported -90 deg for 45 s while the vehicle was at -65 deg.
  // With such a prediction the search reaches only track_window_rad + this rate x the time
  // since the last measurement (at most max_yaw_change_rad) [rad/s], 0 .. 1 deg/s
  // (0: never beyond track_window_rad). 0.2 deg/s: a slanted wall 25 deg off needs 75 s
  // without a measurement before it may be tried, a compass wandering 10 deg in that time is
  // still found (its axes are within track_window_rad of the prediction).
  float motion_drift_rate_rps = icam::slam::deg_to_rad(0.2f);
  // ... and a peak beyond track_window_rad is taken only after it has been the candidate on
  // this many consecutive scans, each within far_peak_agreement_rad of the previous one
  // (relative to the prediction: a world-fixed wall stays put while the vehicle turns),
  // 1 .. 50: one scan's chance alignment of clutter does not swing the heading by 20 deg.
  uint8_t far_peak_confirm_scans = 5;
  // Agreement between consecutive far candidates [rad], 0.5 .. 5 deg.
  float far_peak_agreement_rad = icam::slam::deg_to_rad(2.0f);

  // --- slanted walls as a reference (learned while the axes are measured) ---
  // A wall off the axes is no axis, but it is fixed in the world: seen beside measured axes,
  // its direction relative to them is learned, and when it alone is in view (the hall's 25 deg
  // wall after the turn at its corner, out of the URG-04LX's 5.6 m reach of any other wall) it
  // measures the heading. false: slanted walls are only rejected.
  bool learn_slanted_walls = true;
  // A second peak counts as a slanted wall only farther from the axes' peak than
  // track_window_rad + slanted_track_window_rad (20 deg by default: nearer, the wall's two
  // readings, as itself and as an axis, overlap and the prediction cannot tell them apart),
  // ... with at least this fraction of the scan's counted weight, 0.05 .. 1 (min_support applies too).
  float slanted_min_quality = 0.30f;
  // Sightings of one direction agree within this [rad], 0.2 .. 3 deg.
  float slanted_agreement_rad = icam::slam::deg_to_rad(1.0f);
  // A direction is used only after this many sightings beside the axes, 3 .. 200: clutter
  // that lines up for a few scans is not remembered as a wall.
  uint16_t slanted_min_sightings = 10;
  // When no axis peak lies near the prediction, a learned direction's peak is searched
  // within this of where the prediction puts it [rad], 1 .. 20 deg. As wide as
  // track_window_rad: the IMU's yaw change wanders about 3 deg per scan indoors (its
  // compass), and with 5 deg the hall lost the wall after a few scans and the prediction
  // wandered until the slanted wall, read as an axis, captured it.
  float slanted_track_window_rad = icam::slam::deg_to_rad(10.0f);

  // --- scan-to-scan rotation (scan_rotation.h) ---
  // The turn since the previous scan, from correlating the two scans' direction histograms
  // (any surface, not only orthogonal walls), is added to the prediction before the folded
  // histogram is read. Off by default: on the UAV the vehicle's own yaw change is the
  // prediction (target/apps); rig/replay turns it on for the wheeled robots' real logs,
  // which turn on the spot where the folded histogram sees no wall (ACES: 60 degrees
  // without a measurement, then the next one locks onto the wrong quarter).
  bool track_rotation = false;
  // The rotation is searched within this of the caller's predicted turn [rad], 5 .. 89 deg.
  float rotation_search_rad = icam::slam::deg_to_rad(45.0f);
  // Each of the two scans needs at least this much direction weight [m^3] (the folded
  // histogram's unit), 0.1 .. 20.
  float rotation_min_weight = 2.0f;
  // Normalised correlation at the peak below this is not a rotation, 0 .. 1.
  float rotation_min_quality = 0.5f;
};

// Where the caller's prediction comes from (HeadingEstimator::update).
enum class PredictionSource : uint8_t {
  // The previous heading (or a rate guess): may be far off after a fast turn, so a peak up
  // to max_yaw_change_rad away is taken at once.
  kContinuity,
  // The previous heading plus the vehicle's own measured yaw change (IMU, odometry): good to
  // its drift, so a far peak is held to motion_drift_rate_rps and far_peak_confirm_scans.
  kVehicleMotion,
};

}  // namespace icam::heading
