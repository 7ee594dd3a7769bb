// `icam-host --param NAME=VALUE`: sets one SLAM or heading parameter of the SLAM board by its
// field name, so a bench run can give the board the parameters an offline run used (the
// real-log replay, rig/replay/README.md) without a rebuild. The names are the fields of
// slam::SlamParams and heading::HeadingParams ("slam.line_min_length_m",
// "heading.min_quality"); angles are given in degrees under a *_deg name
// ("slam.min_incidence_deg"); "prediction" is 0 (zero motion) or 1 (constant velocity);
// "heading.track_rotation" is 0 or 1; "initial_yaw_deg" is the board's known start heading; "laser.start_step", "laser.end_step",
// "laser.cluster" the steps the board asks the laser for; "scan_health.frozen_scans" the copies
// in a row that are a frozen laser. No heap: a fixed table.
#pragma once
#include <stddef.h>

#include "target/apps/slam_board.h"

namespace icam::host {

enum class ParamError : uint8_t {
  kNone,
  kNoEquals,      // not NAME=VALUE
  kUnknownName,
  kBadNumber,     // VALUE is not a finite number
  kOutOfRange,    // a count outside 0..65535, a prediction or flag not 0 or 1, a step or cluster off the wire, frozen scans outside 1..50
};

// Applies "NAME=VALUE" to params. Leaves params unchanged on an error.
ParamError apply_param(const char* name_equals_value, apps::SlamBoardParams* params);
const char* describe(ParamError e);

// The names apply_param knows, for --help and for the rig's check that it can pass every
// replay parameter on (tests/target/ports).
size_t param_count();
const char* param_name(size_t i);

}  // namespace icam::host
