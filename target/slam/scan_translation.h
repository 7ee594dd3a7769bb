// The displacement between two consecutive scans from the scans alone (laser odometry), for
// an axis the map does not measure: in a corridor the walls along it say nothing about the
// motion along it, but door frames, recesses, furniture and the corridor's far end do, and
// OrthoSlam's matching uses only long axis-parallel lines. Both scans are turned into the
// world's orientation by their headings; per world axis, the histogram of the points' positions
// along it (only points on surfaces that face that axis: the points of a wall running along
// the axis are spread along it up to where the range or the field of view cuts them, which
// moves with the vehicle and would pull the answer to zero) is correlated with the previous
// scan's, within the distance the vehicle can have moved. The peak is refined by a parabola.
// An axis whose correlation has no clear peak (a featureless corridor, no surfaces across
// it) is not measured, unless it was measured shortly before: then the vehicle is taken to
// keep the velocity last measured on it (coast_s). The result is OrthoSlam::step's
// MotionPrior, per axis.
#pragma once
#include <stdint.h>

#include "target/slam/pose2.h"
#include "target/slam/scan.h"
#include "target/slam/scan_points.h"
#include "target/slam/slam_params.h"

namespace icam::slam {

struct ScanTranslationParams {
  // Histogram bin width [m], 0.01 .. 0.2 (sub-bin accuracy from the parabola).
  float bin_width_m = 0.05f;
  // Points farther from the vehicle than this are not used [m], 1 .. 0.5 * bins * bin width
  // (the histogram spans +-kTranslationBins / 2 bins).
  float max_range_m = 12.0f;
  // Largest displacement searched [m/s of time since the previous scan], 0.1 .. 5, plus
  // search_margin_m [m], 0 .. 1.
  float max_speed_mps = 1.0f;
  float search_margin_m = 0.1f;
  // A point's surface direction is the chord between its neighbours this many points away
  // on each side (or the point itself where one side has none: the ends of the view, a
  // gap), 1 .. 5. A neighbour is on the same surface when it is no farther than
  // neighbour_gap_m per point [m], 0.05 .. 1, or than a surface seen at grazing_incidence_rad
  // [rad], 2 .. 30 deg, would put it (far beams land far apart on a wall along the view: its
  // points lie at fixed bearings and move with the vehicle, so they must be recognised as the
  // wall they are, not counted as isolated features).
  uint8_t neighbour_points = 2;
  float neighbour_gap_m = 0.3f;
  float grazing_incidence_rad = deg_to_rad(30.0f);
  // A point counts for an axis when its surface faces it: the surface's direction is at
  // least this far from the axis [rad], 10 .. 80 deg.
  float min_facing_rad = deg_to_rad(45.0f);
  // Whether isolated points (no neighbours on the same surface: clutter, or a wall seen at
  // a grazing angle, whose points lie at fixed bearings and so move with the vehicle) count
  // for both axes.
  bool count_isolated = true;
  // A point whose neighbours k points away are too far apart for the same surface is still
  // on one when it lies within this fraction of their chord's length from the chord, 0 .. 0.2
  // (0: off): the three points are on a straight wall seen at a grazing angle, not clutter.
  // Such a wall's points lie at fixed bearings and move with the vehicle; counted as isolated
  // points for the axis along the wall they pull the correlation towards zero motion. On ACES
  // (odometry as the reference) 0.02 takes the tracker's slope along y from 0.89 to 0.96 and
  // along x from 0.955 to 0.970, but it also leaves more corridor scans unmeasured (the
  // grazing points were what "measured" them), and with the SLAM the short relations get
  // worse (rig/replay/README.md, "Scan odometry's bias"), so it is off.
  float collinear_ratio = 0.0f;
  // Each scan needs at least this many counted points for an axis, 3 .. 500.
  uint16_t min_points = 20;
  // Normalised correlation at the peak below this is not a measurement, 0 .. 1.
  float min_quality = 0.4f;
  // The peak must stand out: the correlation this far from it [m], 0.05 .. 1, on both sides
  // (within the search), must be below peak_ratio of the peak's, 0 .. 1.
  float peak_flank_m = 0.25f;
  float peak_ratio = 0.8f;
  // An axis without a measurement reports the velocity last measured on it times the time
  // since the previous scan for up to this long after that measurement [s], 0 .. 10 (0:
  // never; the velocity is bounded by max_speed_mps): a stretch of corridor with nothing
  // across it is short (a few scans between door
  // frames) and the vehicle keeps moving through it; zero motion there loses the move. On
  // ACES (no odometry) the relations spanning <= 2 s: 0.099 m without, 0.084 m with 2 s.
  float coast_s = 2.0f;
};

// Bins of one axis's histogram (12 m either side at 5 cm).
constexpr uint16_t kTranslationBins = 480;

struct AxisTranslation {
  bool valid = false;
  float move_m = 0.0f;    // displacement of the vehicle along the axis since the previous scan
  float quality = 0.0f;   // normalised correlation at the peak
  uint16_t points = 0;    // of the current scan counted for this axis
  // valid from the last measured velocity (ScanTranslationParams::coast_s), not measured.
  bool coasted = false;
};

struct ScanTranslation {
  AxisTranslation x;
  AxisTranslation y;
};

class ScanTranslationTracker {
 public:
  ScanTranslationTracker(PointScratch points, const ScanTranslationParams& params = ScanTranslationParams{});
  // Forgets the previous scan.
  void reset();
  // The displacement since the previous scan (none for the first one after reset());
  // yaw_rad: the scan's heading (world frame), now_ms: its time (bounds the search).
  ScanTranslation measure(const Scan& scan, float yaw_rad, uint32_t now_ms);

  const ScanTranslationParams& params() const { return params_; }

 private:
  struct Histogram {
    float bin[kTranslationBins];
    uint16_t points;
  };
  void fill(const Scan& scan, float yaw_rad);
  AxisTranslation correlate(const Histogram& now, const Histogram& before, float reach_m) const;
  float correlation(const Histogram& now, const Histogram& before, int16_t shift) const;

  ScanTranslationParams params_;
  ScanPoints points_;
  Histogram now_[2] = {};     // x, y
  Histogram before_[2] = {};
  bool has_previous_ = false;
  uint32_t previous_ms_ = 0;
  // Per axis (x, y): the velocity last measured [m/s] and the time since [s] (coast_s).
  float velocity_mps_[2] = {0.0f, 0.0f};
  float since_measured_s_[2] = {0.0f, 0.0f};
  bool have_velocity_[2] = {false, false};
};

// A tracker with a points buffer of its own (tests, rig/replay).
template <uint16_t Capacity = kFullScanPoints>
class StandaloneScanTranslationTracker : private PointStorage<Capacity>, public ScanTranslationTracker {
 public:
  explicit StandaloneScanTranslationTracker(const ScanTranslationParams& params = ScanTranslationParams{})
      : PointStorage<Capacity>(), ScanTranslationTracker(PointStorage<Capacity>::scratch(), params) {}
  StandaloneScanTranslationTracker(const StandaloneScanTranslationTracker&) = delete;
  StandaloneScanTranslationTracker& operator=(const StandaloneScanTranslationTracker&) = delete;
};

}  // namespace icam::slam
