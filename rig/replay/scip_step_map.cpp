#include "rig/replay/scip_step_map.h"

#include <cmath>
#include <numbers>

namespace rig::replay {

StepMap map_beams_to_steps(std::size_t beams, double first_angle_rad, double beam_step_rad,
                           const devices::hokuyo::HokuyoModel& model) {
  StepMap m;
  m.step_of_beam.assign(beams, -1);
  m.beam_of_step.assign(model.ares, -1);
  m.error_rad.assign(beams, 0.0);
  const double rad_per_step = 2.0 * std::numbers::pi / static_cast<double>(model.ares);
  double sum_abs = 0.0;
  std::size_t placed = 0;
  for (std::size_t i = 0; i < beams; ++i) {
    const double angle = first_angle_rad + static_cast<double>(i) * beam_step_rad;
    const double s = std::round(angle / rad_per_step + static_cast<double>(model.afrt));
    if (s < static_cast<double>(model.amin) || s > static_cast<double>(model.amax)) {
      ++m.beams_lost;
      continue;
    }
    const auto step = static_cast<int32_t>(s);
    if (m.beam_of_step[static_cast<std::size_t>(step)] >= 0) {
      ++m.beams_lost;
      continue;
    }
    m.beam_of_step[static_cast<std::size_t>(step)] = static_cast<int32_t>(i);
    m.step_of_beam[i] = step;
    const double err = model.step_angle_rad(static_cast<uint16_t>(step)) - angle;
    m.error_rad[i] = err;
    m.max_abs_error_rad = std::max(m.max_abs_error_rad, std::abs(err));
    sum_abs += std::abs(err);
    ++placed;
    if (m.first_step < 0 || step < m.first_step) m.first_step = step;
    if (step > m.last_step) m.last_step = step;
  }
  m.mean_abs_error_rad = placed > 0 ? sum_abs / static_cast<double>(placed) : 0.0;
  return m;
}

}  // namespace rig::replay
