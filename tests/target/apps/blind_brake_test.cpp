// BlindBrake: the tilt against the last velocity when the pose is lost, bounded in stick and
// time, in the body frame; flown here on a point mass whose acceleration per stick differs
// from the brake's model (the real vehicle is not the model), with the AR100B's drag left out
// (the worst case: nothing else slows it).
#include <gtest/gtest.h>

#include <cmath>

#include "target/apps/blind_brake.h"

using icam::apps::BlindBrake;
using icam::apps::BlindBrakeParams;

namespace {

constexpr float kDt = 0.2f;  // the nav board's control period
constexpr float kHalfPi = 1.5707963f;

struct PointMass {
  float vx = 0.0f, vy = 0.0f, x = 0.0f, y = 0.0f;
  float accel_per_stick = 3.1f;
  // Body sticks at yaw → world acceleration (inverse of the brake's world → body rotation).
  void fly(float yaw, float u_x, float u_y, float dt) {
    const float c = std::cos(yaw), s = std::sin(yaw);
    vx += accel_per_stick * (c * u_x - s * u_y) * dt;
    vy += accel_per_stick * (s * u_x + c * u_y) * dt;
    x += vx * dt;
    y += vy * dt;
  }
};

// Brakes a point mass from (vx, vy) at yaw until the brake ends; returns the periods braked.
int brake(BlindBrake& b, PointMass& m, float yaw) {
  b.start(m.vx, m.vy);
  int periods = 0;
  float ux = 0, uy = 0;
  while (b.step(yaw, kDt, &ux, &uy)) {
    EXPECT_LE(std::hypot(ux, uy), BlindBrakeParams{}.max_stick + 1e-6f);
    m.fly(yaw, ux, uy, kDt);
    ++periods;
    if (periods > 100) break;
  }
  for (int i = 0; i < 5; ++i) m.fly(yaw, 0, 0, kDt);  // then hover sticks: it coasts on what is left
  return periods;
}

}  // namespace

TEST(BlindBrake, StopsTheMissionSpeedWithinASecondAndAHalf) {
  BlindBrake b;
  PointMass m;
  m.vx = 0.3f;  // the mission's cruise speed
  const int periods = brake(b, m, 0.0f);
  EXPECT_LE(periods * kDt, 1.6f);
  EXPECT_LT(std::hypot(m.vx, m.vy), 0.04f);
  EXPECT_LT(m.x, 0.35f);  // coasting at zero tilt would never stop without drag
  EXPECT_GT(m.vx, -0.02f) << "the brake must not fly it backwards";
  EXPECT_EQ(b.brakes(), 1u);
  EXPECT_FALSE(b.active());
}

TEST(BlindBrake, SticksAreInTheBodyFrame) {
  BlindBrake b;
  b.start(0.3f, 0.0f);  // flying world +x
  float ux = 0, uy = 0;
  ASSERT_TRUE(b.step(kHalfPi, kDt, &ux, &uy));  // facing world +y: +x world is to the right
  EXPECT_NEAR(ux, 0.0f, 1e-5f);
  EXPECT_GT(uy, 0.1f);  // tilt to the left (body +y) opposes a velocity to the right
  EXPECT_NEAR(uy, 0.15f, 1e-5f);  // gain 0.5 stick per m/s
}

// Open loop: a vehicle 35 % weaker keeps some speed, one 45 % stronger overshoots into a
// slow reverse; both are far slower than the 0.5 m/s they had.
TEST(BlindBrake, AStrongerOrWeakerVehicleStillEndsSlowerAndNeverReversesMuch) {
  for (float a : {2.0f, 3.1f, 4.5f}) {
    BlindBrake b;
    PointMass m;
    m.accel_per_stick = a;
    m.vx = 0.0f;
    m.vy = -0.5f;
    brake(b, m, 0.3f);
    EXPECT_LT(std::hypot(m.vx, m.vy), 0.5f * 0.5f) << a;
    EXPECT_LT(m.vy, 0.4f * 0.5f) << a;
  }
}

TEST(BlindBrake, BoundedInTime) {
  BlindBrakeParams p;
  p.max_brake_s = 1.0f;
  p.accel_mps2_per_stick = 0.5f;  // a model that predicts a slow stop
  BlindBrake b(p);
  b.start(1.0f, 0.0f);
  float ux = 0, uy = 0;
  int periods = 0;
  while (b.step(0.0f, kDt, &ux, &uy)) ++periods;
  EXPECT_EQ(periods, 5);
}

TEST(BlindBrake, NothingToStopOrDisabledOrBadInputIsNoBrake) {
  float ux = 7, uy = 7;
  BlindBrake still;
  still.start(0.01f, 0.0f);
  EXPECT_FALSE(still.step(0.0f, kDt, &ux, &uy));
  BlindBrakeParams off;
  off.gain_stick_per_mps = 0.0f;
  BlindBrake disabled(off);
  disabled.start(0.3f, 0.0f);
  EXPECT_FALSE(disabled.step(0.0f, kDt, &ux, &uy));
  BlindBrake nan;
  nan.start(std::nanf(""), 0.0f);
  EXPECT_FALSE(nan.step(0.0f, kDt, &ux, &uy));
  EXPECT_EQ(ux, 7);  // sticks untouched
  EXPECT_EQ(uy, 7);
  BlindBrake stopped;
  stopped.start(0.3f, 0.0f);
  stopped.stop();
  EXPECT_FALSE(stopped.step(0.0f, kDt, &ux, &uy));
}
