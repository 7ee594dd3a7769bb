// Range checks of the SLAM's table (the ranges its comments state), run before a table
// loaded at start-up or sent from the ground station is used. Same error types as the
// controllers' and the nav's checks (target/control/param_check.h).
#pragma once

#include "target/control/param_check.h"
#include "target/slam/scan_icp.h"
#include "target/slam/scan_translation.h"
#include "target/slam/slam_params.h"

namespace icam::slam {

using control::ParamError;
using control::ParamIssue;

ParamIssue check(const SlamParams& p);
ParamIssue check(const ScanTranslationParams& p);
ParamIssue check(const ScanIcpParams& p);

}  // namespace icam::slam
