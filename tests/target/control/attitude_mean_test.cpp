// The period's mean attitude (target/control/attitude_mean.h): the mean of what came, a fresh
// start after each take, nothing when nothing came; and what it buys the dead reckoning along
// an unmeasured axis with the rig's attitude noise (4 samples a period at 20 Hz).
#include "target/control/attitude_mean.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "target/control/velocity_estimator.h"
#include "tests/target/control/ar100b_test_model.h"
#include "tests/target/control/closed_loop.h"

namespace icam::testing {
namespace {

using control::AttitudeMean;

TEST(AttitudeMean, TakesTheMeanOfWhatCameAndStartsAfresh) {
  AttitudeMean m;
  m.add(0.01f, -0.02f);
  m.add(0.03f, 0.04f);
  m.add(0.02f, 0.07f);
  EXPECT_EQ(m.samples(), 3u);
  float roll = 0.0f;
  float pitch = 0.0f;
  ASSERT_TRUE(m.take(&roll, &pitch));
  EXPECT_NEAR(roll, 0.02f, 1e-7f);
  EXPECT_NEAR(pitch, 0.03f, 1e-7f);
  EXPECT_EQ(m.samples(), 0u);
  m.add(-0.5f, 0.25f);  // the next period's mean owes nothing to the last one's samples
  ASSERT_TRUE(m.take(&roll, &pitch));
  EXPECT_FLOAT_EQ(roll, -0.5f);
  EXPECT_FLOAT_EQ(pitch, 0.25f);
}

TEST(AttitudeMean, NoSampleLeavesTheCallersAttitudeAlone) {
  AttitudeMean m;
  float roll = 0.1f;
  float pitch = -0.2f;
  EXPECT_FALSE(m.take(&roll, &pitch));
  EXPECT_FLOAT_EQ(roll, 0.1f);
  EXPECT_FLOAT_EQ(pitch, -0.2f);
}

// Dead reckoning of x (never measured) at a constant 0.3 m/s-ish stick for 60 s, the attitude
// reported every 50 ms with the rig's white noise (rig/devices/ar100b/sensor_models.h, 3
// mrad), fed either as the period's last sample or as the mean of its four. Returns the RMS
// over `runs` seeds of the dead-reckoned position's error at the end.
double dead_reckoning_rms_m(bool mean_of_period, int runs) {
  constexpr double kNoiseSd_rad = 0.003;
  constexpr int kStepsPerSample = 50;  // 20 Hz at 1 ms
  constexpr int kPeriods = 300;        // 60 s
  double sum_sq = 0.0;
  for (int seed = 1; seed <= runs; ++seed) {
    Ar100bTestModel model;
    std::mt19937 rng(static_cast<unsigned>(seed));
    std::normal_distribution<double> noise(0.0, kNoiseSd_rad);
    control::VelocityEstimator ve;
    AttitudeMean mean;
    const control::Sticks u{0.015f, 0.0f, 0.15f, 0.0f};  // ~4.6 mrad of tilt: about 0.3 m/s
    double x_est_m = 0.0;
    float roll = 0.0f;
    float pitch = 0.0f;
    for (int k = 0; k < kPeriods; ++k) {
      for (int i = 1; i <= kPhysicsStepsPerPeriod; ++i) {
        model.step(u, kPhysicsDt_s);
        if (i % kStepsPerSample == 0) {
          roll = static_cast<float>(-model.state().roll_cmd + noise(rng));
          pitch = static_cast<float>(model.state().pitch_cmd + noise(rng));
          mean.add(roll, pitch);
        }
      }
      control::VelocityInput in;
      in.x_measured = false;
      in.y_m = static_cast<float>(model.state().y_m);
      in.attitude_valid = true;
      in.yaw_rad = static_cast<float>(model.state().yaw_rad);
      in.roll_rad = roll;
      in.pitch_rad = pitch;
      float mean_roll = 0.0f;
      float mean_pitch = 0.0f;
      if (mean.take(&mean_roll, &mean_pitch) && mean_of_period) {
        in.roll_rad = mean_roll;
        in.pitch_rad = mean_pitch;
      }
      ve.update(in, kControlDt_s);
      x_est_m += ve.vx_mps() * kControlDt_s;
    }
    EXPECT_GT(model.state().x_m, 12.0);  // it flew: ~0.3 m/s for a minute
    const double err = x_est_m - model.state().x_m;
    sum_sq += err * err;
  }
  return std::sqrt(sum_sq / runs);
}

TEST(AttitudeMean, HalvesTheNoiseOfDeadReckoningAlongAnUnmeasuredAxis) {
  constexpr int kRuns = 16;
  const double last_sample_m = dead_reckoning_rms_m(false, kRuns);
  const double period_mean_m = dead_reckoning_rms_m(true, kRuns);
  std::printf("[figures] 60 s dead reckoning at ~0.3 m/s, 3 mrad attitude noise at 20 Hz: RMS error %.3f m (last "
              "sample) -> %.3f m (period mean)\n",
              last_sample_m, period_mean_m);
  // Four samples instead of one: sqrt(4) less noise in the integrated tilt; allow for the
  // seeds' spread.
  EXPECT_LT(period_mean_m, 0.7 * last_sample_m);
  EXPECT_GT(last_sample_m, 0.1);  // the noise matters at this speed: the test has something to show
}

}  // namespace
}  // namespace icam::testing
