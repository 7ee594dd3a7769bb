// The SICK's 180° scan laid onto a Hokuyo's SCIP steps, for `--through-wire`: which step
// carries each logged beam, and which logged beam (if any) each step carries.
//
// A logged beam i lies at first_angle_rad + i * beam_step_rad (rig/replay/README.md "Beam
// geometry"); SCIP step s at (s - AFRT) * 2π / ARES (scip2.md "Step geometry"). Each beam goes
// to the step nearest its angle; its angular error is the step's angle minus the beam's. A
// step that no beam lands on carries no range (the twin reports the model's "no return"
// code). Two beams nearest the same step (a step coarser than the beams) keep the first and
// count the other as lost; a beam outside AMIN..AMAX is lost too.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rig/devices/hokuyo/hokuyo_model.h"

namespace rig::replay {

struct StepMap {
  std::vector<int32_t> step_of_beam;   // per beam: its step, or -1 (lost)
  std::vector<int32_t> beam_of_step;   // per step 0 .. ARES-1: the beam it carries, or -1
  std::vector<double> error_rad;       // per beam: step angle - beam angle (0 for a lost beam)
  double max_abs_error_rad = 0.0;
  double mean_abs_error_rad = 0.0;
  std::size_t beams_lost = 0;          // outside AMIN..AMAX, or a step already taken
  int32_t first_step = -1;             // the lowest and highest step that carries a beam
  int32_t last_step = -1;
};

StepMap map_beams_to_steps(std::size_t beams, double first_angle_rad, double beam_step_rad,
                           const devices::hokuyo::HokuyoModel& model);

}  // namespace rig::replay
