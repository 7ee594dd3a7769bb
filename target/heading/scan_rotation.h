// The rotation between two consecutive scans from their surface directions alone, without
// any wall model: the histogram of local surface directions (modulo 180 degrees, in the
// scanner's frame) of one scan is the previous scan's shifted by minus the turn between
// them, whatever the walls' directions are. Clutter, slanted walls and round rooms correlate
// as well as orthogonal walls, so the turn is followed through the places where the folded
// (Manhattan) histogram has no peak worth a measurement, and through turns faster than the
// caller's prediction: the rig's wheeled robots turn 60 degrees while the folded histogram
// sees nothing, and the next measurement is then nearer a wrong quarter than the right one.
// The correlation is searched around the caller's predicted turn and refined below the bin
// width by a parabola through the best three shifts.
#pragma once
#include <stdint.h>

#include "target/heading/heading_params.h"

namespace icam::heading {

struct ScanRotation {
  bool valid = false;       // a rotation was measured
  float rotation_rad = 0.0f;  // yaw now minus yaw at the previous scan (counter-clockwise positive)
  // Normalised correlation at the peak, 0 .. 1 (1: the same directions, shifted).
  float quality = 0.0f;
};

class ScanRotationTracker {
 public:
  // Forgets the previous scan (the next one cannot be compared).
  void clear();
  // The directions of the current scan: begin_scan(), add() per direction, then
  // measure(); the current scan becomes the previous one for the next measure().
  void begin_scan();
  // angle_rad: a surface direction in the scanner's frame (any value, folded modulo pi).
  void add(float angle_rad, float weight);
  // The rotation since the previous scan, searched within params.rotation_search_rad of
  // predicted_rotation_rad. Invalid without a previous scan, when either scan carried less
  // than params.rotation_min_weight, or when the peak's quality is below
  // params.rotation_min_quality.
  ScanRotation measure(float predicted_rotation_rad, const HeadingParams& params);

 private:
  float correlation(int16_t shift) const;

  float current_[kRotationBins] = {};
  float previous_[kRotationBins] = {};
  float current_weight_ = 0.0f;
  float previous_weight_ = 0.0f;
  bool has_previous_ = false;
};

}  // namespace icam::heading
