#include "control/servo_controller.h"

#include <algorithm>
#include <cmath>

namespace divertrack {

namespace {

double Clamp(double v, double lo, double hi) {
  return std::min(std::max(v, lo), hi);
}

}  // namespace

ServoErrors ComputeServoErrors(const ServoTarget &t, double target_size) {
  ServoErrors e;
  if (t.width <= 0 || t.height <= 0)
    return e;
  const double half_w = 0.5 * t.width, half_h = 0.5 * t.height;
  e.yaw = Clamp((t.cx - half_w) / half_w, -1.0, 1.0);
  e.pitch = Clamp((half_h - t.cy) / half_h, -1.0, 1.0);
  // sqrt of the area fraction: less sensitive than the height to a diver turning sideways.
  const double area = std::max(t.box_width, 0.0) * std::max(t.box_height, 0.0);
  const double size = std::sqrt(area / (double(t.width) * t.height));
  // Receding, the error is the distance's relative error: the size goes as one over the
  // distance, so target / size - 1 = (distance - set distance) / set distance, and a diver
  // at 1.5x the distance pushes with 0.5 (1 - size / target would give 0.33, and the vehicle
  // would trail a cruising diver). Closing in, it stays 1 - size / target, which brakes
  // harder than the distance's error would near a person (-1 at twice the size). Both have
  // the same slope at the setpoint.
  if (target_size > 0.0)
    e.surge = size > target_size ? Clamp(1.0 - size / target_size, -1.0, 1.0)
              : size > 0.0       ? Clamp(target_size / size - 1.0, -1.0, 1.0)
                                 : 1.0;
  return e;
}

double ApplyDeadBand(double error, double band) {
  band = Clamp(band, 0.0, 0.99);
  const double magnitude = std::fabs(error);
  if (magnitude <= band)
    return 0.0;
  return std::copysign((magnitude - band) / (1.0 - band), error);
}

double QuantizeCommand(double value) {
  if (!std::isfinite(value))
    return 0.0;
  const double q = std::round(value / kCommandStep) * kCommandStep;
  return q == 0.0 ? 0.0 : q;  // no "-0" in the record
}

namespace {

// Rounded to the nearest step, an output saturated at its limit could land up to half a step
// beyond it: the limit, in whole steps (rounded down), caps the rounded command.
double QuantizeWithin(double value, const PidGains &g) {
  const double steps = std::floor(Clamp(g.max_output, 0.0, 1.0) / kCommandStep + 1e-9);
  const double limit = steps * kCommandStep;
  return Clamp(QuantizeCommand(value), -limit, limit);
}

}  // namespace

void PidAxis::Reset() {
  integral_ = 0.0;
  previous_error_ = 0.0;
  have_previous_ = false;
}

double PidAxis::Update(double error, double dt, const PidGains &g) {
  const double limit = Clamp(g.max_output, 0.0, 1.0);
  const double p = g.kp * error;
  double d = 0.0;
  if (dt > 0.0 && have_previous_)
    d = g.kd * (error - previous_error_) / dt;
  if (dt > 0.0 && g.ki != 0.0) {
    const double candidate = integral_ + error * dt;
    const double unsaturated = p + g.ki * candidate + d;
    // Integrate only while that does not push a saturated output further out.
    if (std::fabs(unsaturated) <= limit || unsaturated * error < 0.0)
      integral_ = candidate;
    // The integral alone never commands more than the limit.
    const double bound = limit / std::fabs(g.ki);
    integral_ = Clamp(integral_, -bound, bound);
  }
  previous_error_ = error;
  have_previous_ = true;
  return Clamp(p + g.ki * integral_ + d, -limit, limit);
}

void ServoController::Reset() {
  yaw_.Reset();
  pitch_.Reset();
  surge_.Reset();
  errors_ = ServoErrors();
  have_time_ = false;
  have_step_ = false;
}

ServoCommand ServoController::Neutral() {
  Reset();
  return ServoCommand();
}

ServoCommand ServoController::Update(const ServoTarget &target, double time_seconds,
                                     const ServoConfig &c) {
  double dt = 0.0;
  if (std::isfinite(time_seconds)) {
    if (have_time_) {
      dt = time_seconds - last_time_;
      if (dt <= 0.0 || dt > c.max_dt) {
        // Backwards or after a gap: the old integral and slope say nothing about now.
        yaw_.Reset();
        pitch_.Reset();
        surge_.Reset();
        dt = 0.0;
      }
    }
    last_time_ = time_seconds;
    have_time_ = true;
  } else if (have_step_) {
    dt = c.fallback_dt;
  }
  have_step_ = true;

  errors_ = ComputeServoErrors(target, c.target_size);
  ServoCommand cmd;
  cmd.yaw = QuantizeWithin(yaw_.Update(ApplyDeadBand(errors_.yaw, c.dead_band), dt, c.yaw), c.yaw);
  cmd.pitch = QuantizeWithin(pitch_.Update(ApplyDeadBand(errors_.pitch, c.dead_band), dt, c.pitch),
                             c.pitch);
  cmd.surge = QuantizeWithin(surge_.Update(ApplyDeadBand(errors_.surge, c.dead_band), dt, c.surge),
                             c.surge);
  cmd.valid = true;
  return cmd;
}

}  // namespace divertrack
