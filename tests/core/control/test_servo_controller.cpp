// Visual-servo errors and the PID: signs, dead band, limits, anti-windup, timing, reset.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "control/servo_controller.h"

using divertrack::ApplyDeadBand;
using divertrack::ComputeServoErrors;
using divertrack::PidAxis;
using divertrack::PidGains;
using divertrack::ServoCommand;
using divertrack::ServoConfig;
using divertrack::ServoController;
using divertrack::ServoTarget;

namespace {

ServoTarget Target(double cx, double cy, double w, double h) {
  ServoTarget t;
  t.cx = cx;
  t.cy = cy;
  t.box_width = w;
  t.box_height = h;
  t.width = 720;
  t.height = 480;
  return t;
}

ServoConfig POnly(double kp) {
  ServoConfig c;
  c.yaw = {kp, 0, 0, 1};
  c.pitch = {kp, 0, 0, 1};
  c.surge = {kp, 0, 0, 1};
  c.dead_band = 0.0;
  return c;
}

}  // namespace

TEST(ServoErrors, SignsAndNormalisation) {
  // Centred, at the target size: no error.
  const double side = 0.2 * std::sqrt(720.0 * 480.0);
  auto e = ComputeServoErrors(Target(360, 240, side, side), 0.2);
  EXPECT_NEAR(e.yaw, 0, 1e-12);
  EXPECT_NEAR(e.pitch, 0, 1e-12);
  EXPECT_NEAR(e.surge, 0, 1e-12);
  // Right and above: turn right, go up; small: go forward. The range error is the distance's
  // relative error: at 3/4 of the size the diver is 4/3 of the distance away.
  e = ComputeServoErrors(Target(540, 120, side * 0.75, side * 0.75), 0.2);
  EXPECT_NEAR(e.yaw, 0.5, 1e-12);
  EXPECT_NEAR(e.pitch, 0.5, 1e-12);
  EXPECT_NEAR(e.surge, 1.0 / 3.0, 1e-12);
  // Half the size, twice the distance: full forward; farther still, clamped.
  e = ComputeServoErrors(Target(360, 240, side / 2, side / 2), 0.2);
  EXPECT_NEAR(e.surge, 1.0, 1e-12);
  e = ComputeServoErrors(Target(360, 240, side / 4, side / 4), 0.2);
  EXPECT_NEAR(e.surge, 1.0, 1e-12);
  // Closing in, it brakes as 1 - size / target: -0.5 at 1.5 times the size; clamped at the
  // left edge, the bottom edge and four times the size.
  e = ComputeServoErrors(Target(360, 240, side * 1.5, side * 1.5), 0.2);
  EXPECT_NEAR(e.surge, -0.5, 1e-12);
  e = ComputeServoErrors(Target(0, 480, side * 4, side * 4), 0.2);
  EXPECT_NEAR(e.yaw, -1, 1e-12);
  EXPECT_NEAR(e.pitch, -1, 1e-12);
  EXPECT_NEAR(e.surge, -1, 1e-12);
  // A box of no size: the diver is as far as can be.
  e = ComputeServoErrors(Target(360, 240, 0, 0), 0.2);
  EXPECT_NEAR(e.surge, 1.0, 1e-12);
  // Degenerate frame: no error rather than NaN.
  ServoTarget bad = Target(10, 10, 10, 10);
  bad.width = 0;
  e = ComputeServoErrors(bad, 0.2);
  EXPECT_EQ(e.yaw, 0);
}

TEST(ServoErrors, DeadBandIsContinuousAndReachesFullScale) {
  EXPECT_EQ(ApplyDeadBand(0.04, 0.05), 0.0);
  EXPECT_EQ(ApplyDeadBand(-0.05, 0.05), 0.0);
  EXPECT_NEAR(ApplyDeadBand(0.0500001, 0.05), 0.0, 1e-6);
  EXPECT_NEAR(ApplyDeadBand(1.0, 0.05), 1.0, 1e-12);
  EXPECT_NEAR(ApplyDeadBand(-1.0, 0.05), -1.0, 1e-12);
  EXPECT_NEAR(ApplyDeadBand(0.525, 0.05), 0.5, 1e-12);
  EXPECT_EQ(ApplyDeadBand(0.3, 0.0), 0.3);
}

TEST(Pid, ProportionalAndClamp) {
  PidAxis a;
  EXPECT_NEAR(a.Update(0.3, 0.0, {2.0, 0, 0, 1.0}), 0.6, 1e-12);
  EXPECT_NEAR(a.Update(0.9, 0.1, {2.0, 0, 0, 1.0}), 1.0, 1e-12);
  EXPECT_NEAR(a.Update(-0.9, 0.1, {2.0, 0, 0, 0.5}), -0.5, 1e-12);
}

TEST(Pid, DerivativeUsesTheTimeStep) {
  PidAxis a;
  const PidGains g{0.0, 0.0, 0.1, 1.0};
  EXPECT_EQ(a.Update(0.0, 0.0, g), 0.0);  // first sample: no slope
  EXPECT_NEAR(a.Update(0.2, 0.1, g), 0.1 * 0.2 / 0.1, 1e-12);
  EXPECT_NEAR(a.Update(0.2, 0.1, g), 0.0, 1e-12);
}

TEST(Pid, IntegralRemovesSteadyErrorAndDoesNotWindUp) {
  PidAxis a;
  const PidGains g{0.5, 1.0, 0.0, 1.0};
  double u = 0;
  for (int i = 0; i < 10; ++i)
    u = a.Update(0.1, 0.1, g);
  EXPECT_NEAR(u, 0.05 + 0.1, 1e-9);  // 1 s of 0.1 error
  // A large error for a long time: the output saturates and the integral stops growing.
  PidAxis b;
  for (int i = 0; i < 1000; ++i)
    u = b.Update(1.0, 0.1, g);
  EXPECT_EQ(u, 1.0);
  EXPECT_LE(b.integral(), 1.0 + 1e-12);
  // The error reverses: the output follows within a few steps, not after unwinding 100 s.
  int steps = 0;
  while (b.Update(-0.5, 0.1, g) > 0.0 && steps < 100)
    ++steps;
  EXPECT_LT(steps, 15);
}

TEST(ServoController, TimeStepFromTimestampsAndGapsReset) {
  ServoConfig c;
  c.yaw = {0.0, 1.0, 0.0, 1.0};
  c.dead_band = 0.0;
  ServoController s;
  ServoTarget t = Target(540, 240, 100, 100);  // yaw error 0.5
  s.Update(t, 0.0, c);
  ServoCommand cmd = s.Update(t, 0.5, c);
  EXPECT_NEAR(cmd.yaw, 0.25, 1e-4);  // 0.5 error over 0.5 s
  cmd = s.Update(t, 5.0, c);         // 4.5 s gap: starts over
  EXPECT_NEAR(cmd.yaw, 0.0, 1e-4);
  cmd = s.Update(t, 4.0, c);  // backwards: starts over
  EXPECT_NEAR(cmd.yaw, 0.0, 1e-4);
  // No timestamps: the fallback frame duration.
  ServoController n;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  n.Update(t, nan, c);
  cmd = n.Update(t, nan, c);
  EXPECT_NEAR(cmd.yaw, 0.5 * c.fallback_dt, 1e-4);
}

TEST(ServoController, NeutralResetsAndCommandsAreQuantised) {
  ServoConfig c = POnly(0.7);
  ServoController s;
  ServoCommand cmd = s.Update(Target(400.123, 200.456, 80, 60), 0.0, c);
  EXPECT_TRUE(cmd.valid);
  EXPECT_GT(cmd.yaw, 0.0);
  EXPECT_GT(cmd.pitch, 0.0);
  EXPECT_GT(cmd.surge, 0.0);
  for (double v : {cmd.yaw, cmd.pitch, cmd.surge})
    EXPECT_NEAR(v * 1e4, std::round(v * 1e4), 1e-6);
  cmd = s.Neutral();
  EXPECT_FALSE(cmd.valid);
  EXPECT_EQ(cmd.yaw, 0.0);
  EXPECT_EQ(cmd.pitch, 0.0);
  EXPECT_EQ(cmd.surge, 0.0);
}

TEST(ServoController, LimitsPerAxis) {
  ServoConfig c = POnly(10.0);
  c.yaw.max_output = 0.3;
  c.pitch.max_output = 0.2;
  c.surge.max_output = 0.1;
  ServoController s;
  const ServoCommand cmd = s.Update(Target(700, 10, 1, 1), 0.0, c);
  EXPECT_NEAR(cmd.yaw, 0.3, 1e-12);
  EXPECT_NEAR(cmd.pitch, 0.2, 1e-12);
  EXPECT_NEAR(cmd.surge, 0.1, 1e-12);
}
