// Range checks of the controllers' parameter tables (the ranges their comments state), for
// the board to run on a table loaded at start-up or sent from the ground station before it
// is used. A table that fails is not used; the issue names the field.
#pragma once
#include <stdint.h>

#include "target/control/flight_controller.h"

namespace icam::control {

enum class ParamError : uint8_t {
  kNone,
  kNotFinite,     // NaN or infinite
  kOutOfRange,    // outside the range in the table's comment
  kInconsistent,  // each value in range, together impossible (min above max, ...)
};

struct ParamIssue {
  ParamError error = ParamError::kNone;
  const char* field = "";  // e.g. "altitude.out_max"
  bool ok() const { return error == ParamError::kNone; }
};

ParamIssue check(const PidAxisParams& p, const char* prefix_field = "pid");
ParamIssue check(const DeadZoneParams& p, const char* prefix_field = "dead_zone");
ParamIssue check(const VelocityEstimatorParams& p);
ParamIssue check(const HorizontalCascadeParams& p);
ParamIssue check(const FlightControllerParams& p);

// Shared by the tables' checks (nav uses it too).
ParamIssue check_range(float value, float lo, float hi, const char* field);

}  // namespace icam::control
