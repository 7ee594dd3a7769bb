// The SICK -> SCIP step mapping against vectors worked out by hand from scip2.md "Step
// geometry" (angle(step) = (step - AFRT) * 360° / ARES) and the logs' beam geometry
// (-90° + i * 180°/(n-1)).
#include "rig/replay/scip_step_map.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rig::replay {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kErrTolDeg = 1e-9;

using devices::hokuyo::urg_04lx;
using devices::hokuyo::utm_30lx;

TEST(ScipStepMap, AcesOnTheUtm30lx) {
  // 180 beams over 180°: 1.0055866°, 4.0223 UTM steps (0.25°) apart.
  const StepMap m = map_beams_to_steps(180, -90.0 * kDeg, 180.0 / 179.0 * kDeg, utm_30lx());
  EXPECT_EQ(m.beams_lost, 0u);
  EXPECT_EQ(m.first_step, 180);  // -90° = 540 - 360
  EXPECT_EQ(m.last_step, 900);   // +90° = 540 + 360
  EXPECT_EQ(m.step_of_beam[0], 180);
  EXPECT_NEAR(m.error_rad[0] / kDeg, 0.0, kErrTolDeg);
  // beam 1 at -88.9944134°: -355.978 steps from AFRT -> 184 at -89.0°, error -0.0055866°.
  EXPECT_EQ(m.step_of_beam[1], 184);
  EXPECT_NEAR(m.error_rad[1] / kDeg, 1.0 - 180.0 / 179.0, kErrTolDeg);
  // beam 90 at +0.5027933°: 2.011 steps -> 542 at +0.5°, error -0.0027933°.
  EXPECT_EQ(m.step_of_beam[90], 542);
  EXPECT_NEAR(m.error_rad[90] / kDeg, 0.5 - (-90.0 + 90.0 * 180.0 / 179.0), kErrTolDeg);
  EXPECT_EQ(m.step_of_beam[179], 900);
  // The worst beam is 89/179 of a step off: 720 i / 179 mod 1 comes within 1/358 of 1/2.
  EXPECT_NEAR(m.max_abs_error_rad / kDeg, 89.0 / 179.0 * 0.25, kErrTolDeg);
  // Only the steps beams land on carry one; the 180 rest of the 270° say nothing.
  EXPECT_EQ(m.beam_of_step[180], 0);
  EXPECT_EQ(m.beam_of_step[181], -1);
  EXPECT_EQ(m.beam_of_step[184], 1);
  EXPECT_EQ(m.beam_of_step[179], -1);
  EXPECT_EQ(m.beam_of_step[901], -1);
  int carrying = 0;
  for (int32_t b : m.beam_of_step) carrying += b >= 0 ? 1 : 0;
  EXPECT_EQ(carrying, 180);
}

TEST(ScipStepMap, CsailHalfDegreeBeamsLandExactlyOnEveryOtherUtmStep) {
  const StepMap m = map_beams_to_steps(361, -90.0 * kDeg, 0.5 * kDeg, utm_30lx());
  EXPECT_EQ(m.beams_lost, 0u);
  for (std::size_t i = 0; i < 361; ++i) EXPECT_EQ(m.step_of_beam[i], 180 + 2 * static_cast<int32_t>(i));
  EXPECT_NEAR(m.max_abs_error_rad / kDeg, 0.0, 1e-9);
  EXPECT_EQ(m.beam_of_step[181], -1);
  EXPECT_EQ(m.beam_of_step[182], 1);
}

TEST(ScipStepMap, AcesOnTheUrg04lx) {
  // ARES 1024 (0.3515625°), AFRT 384: -90° is exactly 256 steps right of the front.
  const StepMap m = map_beams_to_steps(180, -90.0 * kDeg, 180.0 / 179.0 * kDeg, urg_04lx());
  EXPECT_EQ(m.beams_lost, 0u);
  EXPECT_EQ(m.step_of_beam[0], 128);
  EXPECT_EQ(m.step_of_beam[179], 640);
  // beam 1: -88.9944134° / 0.3515625° = -253.140 -> step 131 at -88.9453125°: +0.0491009°.
  EXPECT_EQ(m.step_of_beam[1], 131);
  EXPECT_NEAR(m.error_rad[1] / kDeg, -253.0 * 0.3515625 - (-90.0 + 180.0 / 179.0), kErrTolDeg);
  EXPECT_LE(m.max_abs_error_rad / kDeg, 0.3515625 / 2.0);
}

TEST(ScipStepMap, BeamsFinerThanTheStepsKeepTheFirstAndCountTheRest) {
  // 0°, 0.1°, ... 0.4° on 0.25° steps: 540, 540.4, 540.8, 541.2, 541.6 -> 540, 540, 541, 541, 542.
  const StepMap m = map_beams_to_steps(5, 0.0, 0.1 * kDeg, utm_30lx());
  EXPECT_EQ(m.beams_lost, 2u);
  EXPECT_EQ(m.beam_of_step[540], 0);
  EXPECT_EQ(m.beam_of_step[541], 2);
  EXPECT_EQ(m.beam_of_step[542], 4);
  EXPECT_EQ(m.step_of_beam[1], -1);
  EXPECT_EQ(m.step_of_beam[3], -1);
  EXPECT_NEAR(m.error_rad[2] / kDeg, 0.25 - 0.2, kErrTolDeg);
}

TEST(ScipStepMap, BeamsOutsideTheValidStepsAreLost) {
  // URG: -135° is step 0 and +135° step 768, both outside AMIN..AMAX = 44..725.
  const StepMap m = map_beams_to_steps(3, -135.0 * kDeg, 135.0 * kDeg, urg_04lx());
  EXPECT_EQ(m.beams_lost, 2u);
  EXPECT_EQ(m.step_of_beam[0], -1);
  EXPECT_EQ(m.step_of_beam[1], 384);
  EXPECT_EQ(m.step_of_beam[2], -1);
  EXPECT_EQ(m.first_step, 384);
  EXPECT_EQ(m.last_step, 384);
}

}  // namespace
}  // namespace rig::replay
