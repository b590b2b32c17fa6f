// Visual-servo control: image-space errors of the diver's box and a PID per axis that turns
// them into normalised yaw, pitch and surge commands (-1..1).
#pragma once

namespace divertrack {

// One axis: gains on the normalised error and a symmetric output limit.
struct PidGains {
  double kp = 0.0;
  double ki = 0.0;
  double kd = 0.0;
  double max_output = 1.0;  // |command| <= max_output, 0..1
};

// The defaults were tuned on the closed loop (docs/closed-loop.md: divertestsrc's vehicle, a
// BlueROV2-class response with 3 frames of latency, the truth as the tracker): a stiffer yaw
// with some integral (the diver's turns are ramps the vehicle must keep up with); a much
// stiffer vertical with damping (the camera looks 14 degrees down and the diver changes depth:
// the old 0.8 left the median centring error at 0.19 vertically); a surge integral (a diver
// cruising at 0.45 m/s needs steady thrust, which proportional control alone only gives at a
// third too far) and 0.8 of full thrust.
struct ServoConfig {
  PidGains yaw{1.5, 0.2, 0.05, 1.0};
  PidGains pitch{2.5, 0.5, 0.2, 1.0};
  PidGains surge{1.0, 0.3, 0.0, 0.8};
  // Errors smaller than this (normalised) count as zero; larger ones are shifted and rescaled
  // so the error stays continuous and still reaches +-1.
  double dead_band = 0.02;
  // Range setpoint: the diver's apparent size sqrt(box area / frame area), 0..1. 0.35 holds a
  // diver 2.5-3 m away with a 70-degree lens: past 3.5 m the water washes the fins' colour out
  // of the colour cue's reach (98-100% of frames found at 3 m or less, 64% at 3.5, 1% at 4).
  double target_size = 0.35;
  // Used when the buffers carry no timestamps.
  double fallback_dt = 1.0 / 30.0;
  // Timestamps further apart than this restart the integral and the derivative.
  double max_dt = 1.0;
};

// Normalised errors, positive in the direction the vehicle should move:
// yaw   > 0: the diver is right of centre (turn right), (cx - W/2) / (W/2);
// pitch > 0: the diver is above centre (go up), (H/2 - cy) / (H/2);
// surge > 0: the diver looks smaller than target_size (go forward): target_size / size - 1
//            (the distance's relative error: size goes as 1 / distance); looking larger,
//            1 - size / target_size (brakes harder); clamped to -1..1.
struct ServoErrors {
  double yaw = 0.0;
  double pitch = 0.0;
  double surge = 0.0;
};

struct ServoCommand {
  double yaw = 0.0;
  double pitch = 0.0;
  double surge = 0.0;
  bool valid = false;  // false: neutral, do not act on it (no diver, failsafe)
};

// What the controller sees of the diver, in pixels of a width x height frame.
struct ServoTarget {
  double cx = 0.0;
  double cy = 0.0;
  double box_width = 0.0;
  double box_height = 0.0;
  int width = 0;
  int height = 0;
};

ServoErrors ComputeServoErrors(const ServoTarget &target, double target_size);

// Continuous dead band: 0 inside +-band, sign(e) (|e| - band) / (1 - band) outside.
double ApplyDeadBand(double error, double band);

// Commands are rounded to this step so that the JSON record, the bus message and the MAVLink
// integers all carry the same value.
constexpr double kCommandStep = 1e-4;
double QuantizeCommand(double value);

// PID on one normalised error with conditional-integration anti-windup (the integral only
// grows while the output is not saturated in the error's direction) and output clamping.
class PidAxis {
 public:
  void Reset();
  // dt <= 0: no time step known (first sample): proportional term only.
  double Update(double error, double dt, const PidGains &gains);
  double integral() const { return integral_; }

 private:
  double integral_ = 0.0;
  double previous_error_ = 0.0;
  bool have_previous_ = false;
};

class ServoController {
 public:
  // One control step for a seen diver at `time_seconds` (NaN when the buffer has none).
  ServoCommand Update(const ServoTarget &target, double time_seconds, const ServoConfig &config);
  // Neutral, invalid command; forgets integral, derivative and time (track lost, no diver).
  ServoCommand Neutral();
  void Reset();

 private:
  PidAxis yaw_, pitch_, surge_;
  ServoErrors errors_;
  double last_time_ = 0.0;
  bool have_time_ = false;
  bool have_step_ = false;  // at least one Update since the last reset
};

}  // namespace divertrack
