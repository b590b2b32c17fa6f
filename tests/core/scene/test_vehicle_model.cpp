// The vehicle's response to commands: terminal speeds, lags and limits, the latency in frames,
// the failsafe's neutral command, and the pose the rates integrate to.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/vehicle_model.h"

namespace divertrack {
namespace {

constexpr double kFrame = 1.0 / 30.0;

VehicleCommand Cmd(double yaw, double heave, double surge, bool valid = true) {
  VehicleCommand c;
  c.yaw = yaw;
  c.heave = heave;
  c.surge = surge;
  c.valid = valid;
  return c;
}

// Holds `c` for `seconds`, one Step a frame.
void Hold(VehicleModel *v, const VehicleCommand &c, double seconds) {
  for (int i = 0; i < std::lround(seconds / kFrame); ++i) {
    v->Command(c);
    v->Step(kFrame);
  }
}

TEST(VehicleModel, FullThrustSettlesAtTheTerminalSpeedsAfterAccelerating) {
  VehicleModel v;
  Hold(&v, Cmd(0, 0, 1), 0.5);
  const VehicleParams &p = v.params();
  // Three frames of latency, then about surge_acceleration from rest.
  const double moving = 0.5 - p.latency_frames * kFrame;
  EXPECT_NEAR(v.state().surge_speed, p.surge_acceleration * moving, 0.03);
  Hold(&v, Cmd(0, 0, 1), 10);
  EXPECT_NEAR(v.state().surge_speed, p.max_surge_speed, 0.01);
  Hold(&v, Cmd(0, 0, 0.5), 20);
  // Thrust against quadratic drag: half thrust gives 1/sqrt(2) of the speed, not half.
  EXPECT_NEAR(v.state().surge_speed, p.max_surge_speed * std::sqrt(0.5), 0.01);
  Hold(&v, Cmd(0, -1, 0), 20);  // down at full thrust
  EXPECT_NEAR(v.state().heave_speed, p.max_heave_speed, 0.01);
}

TEST(VehicleModel, ACommandActsLatencyFramesAfterItWasGiven) {
  VehicleParams p;
  p.latency_frames = 5;
  VehicleModel v;
  v.Configure(p);
  v.Command(Cmd(1, 0, 1));
  for (int i = 0; i < 5; ++i) {
    v.Step(kFrame);
    EXPECT_EQ(v.state().surge_speed, 0.0) << "frame " << i;
    EXPECT_EQ(v.state().yaw_rate, 0.0) << "frame " << i;
  }
  v.Step(kFrame);
  EXPECT_GT(v.state().surge_speed, 0.0);
  EXPECT_GT(v.state().yaw_rate, 0.0);
  EXPECT_TRUE(v.applied().valid);

  // Without latency, at once.
  p.latency_frames = 0;
  v.Configure(p);
  v.Reset(VehicleState());
  v.Command(Cmd(0, 0, 1));
  v.Step(kFrame);
  EXPECT_GT(v.state().surge_speed, 0.0);
}

TEST(VehicleModel, TheTurnRateLagsAndItsChangeIsLimited) {
  VehicleParams p;
  p.latency_frames = 0;
  p.max_yaw_acceleration = 0.0;  // the lag alone first
  VehicleModel v;
  v.Configure(p);
  Hold(&v, Cmd(1, 0, 0), p.yaw_time_constant);
  EXPECT_NEAR(v.state().yaw_rate, p.max_yaw_rate * (1 - std::exp(-1.0)), 0.02);
  Hold(&v, Cmd(1, 0, 0), 3);
  EXPECT_NEAR(v.state().yaw_rate, p.max_yaw_rate, 1e-3);

  p.max_yaw_acceleration = 0.5;  // rad/s^2: the torque, not the lag, sets the pace
  v.Configure(p);
  v.Reset(VehicleState());
  Hold(&v, Cmd(1, 0, 0), 0.5);
  EXPECT_NEAR(v.state().yaw_rate, 0.25, 1e-6);
  Hold(&v, Cmd(-1, 0, 0), 0.2);  // reversing is limited too
  EXPECT_NEAR(v.state().yaw_rate, 0.15, 1e-6);
}

TEST(VehicleModel, AnInvalidCommandIsNeutralAndTheVehicleCoastsToRest) {
  VehicleModel v;
  Hold(&v, Cmd(0.5, 0, 1), 10);
  const double cruising = v.state().surge_speed;
  Hold(&v, Cmd(1, 1, 1, false), 1);  // the failsafe's: its numbers do not count
  EXPECT_LT(v.state().surge_speed, cruising);
  EXPECT_LT(std::fabs(v.state().yaw_rate), 0.05);
  Hold(&v, Cmd(1, 1, 1, false), 60);
  EXPECT_LT(v.state().surge_speed, 0.05);  // quadratic drag: slow, but to rest
  EXPECT_FALSE(v.applied().valid);
}

TEST(VehicleModel, ThePoseIntegratesTheRates) {
  VehicleParams p;
  p.latency_frames = 0;
  VehicleModel v;
  v.Configure(p);
  VehicleState start;
  start.depth = 5.0;
  start.surge_speed = 0.8;  // cruising north
  v.Reset(start);
  Hold(&v, Cmd(0, 0, 0.64), 5);  // thrust balancing drag at 0.8 m/s: 0.8^2 of full
  EXPECT_NEAR(v.state().y, 4.0, 0.02);
  EXPECT_NEAR(v.state().x, 0.0, 1e-9);
  // A full turn at the maximum rate brings the heading back and draws a circle.
  v.Reset(VehicleState());
  p.max_yaw_acceleration = 0.0;
  p.yaw_time_constant = 0.0;
  v.Configure(p);
  const double turn = 2 * M_PI / p.max_yaw_rate;
  Hold(&v, Cmd(1, 0, 0), turn);
  EXPECT_NEAR(v.state().heading, 0.0, 0.03);
  // Rising from 1 m at full thrust stops at the surface.
  start = VehicleState();
  start.depth = 1.0;
  v.Reset(start);
  Hold(&v, Cmd(0, 1, 0), 10);
  EXPECT_EQ(v.state().depth, 0.0);
  EXPECT_GE(v.state().heave_speed, 0.0);
}

TEST(VehicleModel, OutOfRangeCommandsAreClampedAndBadTimesDoNotMove) {
  VehicleParams p;
  p.latency_frames = 0;
  VehicleModel v;
  v.Configure(p);
  Hold(&v, Cmd(0, 0, 50), 20);
  EXPECT_NEAR(v.state().surge_speed, p.max_surge_speed, 0.01);
  v.Reset(VehicleState());
  v.Command(Cmd(NAN, INFINITY, 1));
  v.Step(NAN);
  v.Step(-1);
  EXPECT_EQ(v.state().surge_speed, 0.0);
  v.Step(kFrame);
  EXPECT_EQ(v.applied().yaw, 0.0);
  EXPECT_EQ(v.applied().heave, 0.0);
  EXPECT_GT(v.state().surge_speed, 0.0);
}

TEST(VehicleModel, TheSameCommandsGiveTheSamePath) {
  VehicleModel a, b;
  for (int i = 0; i < 300; ++i) {
    const VehicleCommand c = Cmd(std::sin(i * 0.05), std::cos(i * 0.03) * 0.3, 0.6, i % 50 != 0);
    a.Command(c);
    b.Command(c);
    a.Step(kFrame);
    b.Step(kFrame);
  }
  EXPECT_EQ(a.state().x, b.state().x);
  EXPECT_EQ(a.state().heading, b.state().heading);
  EXPECT_EQ(a.state().depth, b.state().depth);
}

}  // namespace
}  // namespace divertrack
