// The heading estimator's parameter table (paper, section 3): every decision variable of the
// angular-histogram heading, with its unit, default and sensible range.
#pragma once
#include <stdint.h>

#include "target/slam/angles.h"

namespace icam::heading {

// Largest number of histogram bins over the 90 degrees of the folded histogram (0.25 deg bins).
constexpr uint16_t kMaxHistogramBins = 360;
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

}  // namespace icam::heading
