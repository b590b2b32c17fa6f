#include "scene/vehicle_model.h"

#include <algorithm>
#include <cmath>

namespace divertrack {

namespace {

// Integration step: the quadratic drag's rate (2 a / v_max, ~1.2 /s at the defaults) and the
// yaw lag (1 / 0.3 s) are slow next to it, so a frame of up to 0.1 s is split into few steps.
constexpr double kMaxStep = 0.01;

double Clamped(double v) {
  return std::isfinite(v) ? std::clamp(v, -1.0, 1.0) : 0.0;
}

// Thrust against quadratic drag: the command's share of full thrust's acceleration, less a
// drag that balances full thrust at the terminal speed.
double ThrustAgainstDrag(double speed, double command, double acceleration, double max_speed) {
  const double drag = max_speed > 0.0 ? acceleration / (max_speed * max_speed) : 0.0;
  return command * acceleration - drag * speed * std::fabs(speed);
}

}  // namespace

bool VehicleParams::operator==(const VehicleParams &o) const {
  return max_yaw_rate == o.max_yaw_rate && yaw_time_constant == o.yaw_time_constant &&
         max_yaw_acceleration == o.max_yaw_acceleration && max_surge_speed == o.max_surge_speed &&
         surge_acceleration == o.surge_acceleration && max_heave_speed == o.max_heave_speed &&
         heave_acceleration == o.heave_acceleration && latency_frames == o.latency_frames;
}

void VehicleModel::Configure(const VehicleParams &params) {
  params_ = params;
  params_.latency_frames = std::max(0, params.latency_frames);
  in_flight_.assign(static_cast<size_t>(params_.latency_frames), VehicleCommand());
  next_ = 0;
}

void VehicleModel::Reset(const VehicleState &start) {
  state_ = start;
  latest_ = applied_ = VehicleCommand();
  std::fill(in_flight_.begin(), in_flight_.end(), VehicleCommand());
  next_ = 0;
}

void VehicleModel::Command(const VehicleCommand &command) {
  latest_.valid = command.valid;
  latest_.yaw = Clamped(command.yaw);
  latest_.heave = Clamped(command.heave);
  latest_.surge = Clamped(command.surge);
}

void VehicleModel::Step(double dt) {
  // The command of latency_frames frames ago acts now; the newest joins the queue.
  if (in_flight_.empty()) {
    applied_ = latest_;
  } else {
    applied_ = in_flight_[next_];
    in_flight_[next_] = latest_;
    next_ = (next_ + 1) % in_flight_.size();
  }
  if (!(dt > 0.0) || !std::isfinite(dt))
    return;
  const int steps = std::max(1, static_cast<int>(std::ceil(dt / kMaxStep)));
  for (int i = 0; i < steps; ++i)
    Integrate(dt / steps);
}

void VehicleModel::Integrate(double dt) {
  const VehicleParams &p = params_;
  const bool on = applied_.valid;
  // Yaw: a first-order lag towards the commanded rate, its change rate-limited.
  const double target = on ? applied_.yaw * p.max_yaw_rate : 0.0;
  const double lag = p.yaw_time_constant > 0.0 ? 1.0 - std::exp(-dt / p.yaw_time_constant) : 1.0;
  double change = (target - state_.yaw_rate) * lag;
  if (p.max_yaw_acceleration > 0.0)
    change = std::clamp(change, -p.max_yaw_acceleration * dt, p.max_yaw_acceleration * dt);
  state_.yaw_rate += change;
  // Surge and heave: thrust against drag (heave's command is up, its speed down).
  state_.surge_speed += dt * ThrustAgainstDrag(state_.surge_speed, on ? applied_.surge : 0.0,
                                               p.surge_acceleration, p.max_surge_speed);
  state_.heave_speed += dt * ThrustAgainstDrag(state_.heave_speed, on ? -applied_.heave : 0.0,
                                               p.heave_acceleration, p.max_heave_speed);
  // The pose, with the new rates (semi-implicit Euler).
  state_.heading = std::remainder(state_.heading + state_.yaw_rate * dt, 2.0 * M_PI);
  state_.x += state_.surge_speed * std::sin(state_.heading) * dt;
  state_.y += state_.surge_speed * std::cos(state_.heading) * dt;
  state_.depth += state_.heave_speed * dt;
  if (state_.depth < 0.0) {  // at the surface: it cannot rise further
    state_.depth = 0.0;
    state_.heave_speed = std::max(0.0, state_.heave_speed);
  }
}

}  // namespace divertrack
