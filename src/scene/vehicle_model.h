// The vehicle a diver-following camera rides on (issue 17): a small thruster vehicle of the
// BlueROV2 or Aqua class, driven by divercontrolsink's commands (-1..1 per axis). Each axis
// answers as such a vehicle does, not at once:
// - yaw: the turn rate follows the command to max_yaw_rate with a first-order lag, its change
//   limited by max_yaw_acceleration (the thrusters' torque);
// - surge (forward) and heave (vertical; divercontrolsink's `pitch`, which ArduSub takes as
//   heave throttle): thrust proportional to the command against quadratic drag, so that full
//   thrust accelerates from rest at *_acceleration and settles at max_*_speed;
// - every command takes effect latency_frames frames after the frame it was computed on (the
//   tether, the autopilot's loop, the ESCs).
// A command that is not valid (the failsafe's) is neutral: no thrust, so the vehicle coasts
// to rest against its drag. Plain arithmetic on doubles: deterministic for the same commands
// and frame times.
#pragma once

#include <cstddef>
#include <vector>

namespace divertrack {

struct VehicleParams {
  double max_yaw_rate = 0.785;        // rad/s at a yaw command of 1 (45 deg/s)
  double yaw_time_constant = 0.3;     // s, of the turn rate's first-order response (0: none)
  double max_yaw_acceleration = 2.0;  // rad/s^2: how fast the turn rate may change (0: any)
  double max_surge_speed = 1.0;       // m/s at a surge command of 1 (thrust = drag)
  double surge_acceleration = 0.6;    // m/s^2 at full thrust from rest
  double max_heave_speed = 0.5;       // m/s at a heave command of 1
  double heave_acceleration = 0.5;    // m/s^2 at full thrust from rest
  int latency_frames = 3;             // frames between a command and its effect

  bool operator==(const VehicleParams &o) const;
  bool operator!=(const VehicleParams &o) const { return !(*this == o); }
};

// Where the vehicle is and how it moves. World: x east, y north (horizontal, m), depth down
// (m, never above the surface), heading from +y towards +x (rad, 0 = north, -pi..pi).
struct VehicleState {
  double x = 0.0, y = 0.0, depth = 0.0, heading = 0.0;
  double yaw_rate = 0.0;     // rad/s, positive turning right (towards +x from north)
  double surge_speed = 0.0;  // m/s along the heading
  double heave_speed = 0.0;  // m/s, positive down (deeper)
};

struct VehicleCommand {
  double yaw = 0.0, heave = 0.0, surge = 0.0;  // -1..1; heave positive up
  bool valid = false;
};

class VehicleModel {
 public:
  VehicleModel() { Configure(VehicleParams()); }
  // Takes new parameters; the state is kept, the commands in flight are dropped (a new
  // latency has nothing queued yet).
  void Configure(const VehicleParams &params);
  // Puts the vehicle at `start`, at rest unless `start` says otherwise, with no command in
  // flight.
  void Reset(const VehicleState &start);
  // The newest command: it takes effect latency_frames Steps from now. Values are clamped to
  // -1..1; non-finite ones count as 0.
  void Command(const VehicleCommand &command);
  // Advances one frame of `dt` seconds (<= 0 or non-finite: no motion; the queue still moves).
  void Step(double dt);

  const VehicleState &state() const { return state_; }
  const VehicleParams &params() const { return params_; }
  // The command acting on the vehicle during the last Step.
  const VehicleCommand &applied() const { return applied_; }

 private:
  void Integrate(double dt);

  VehicleParams params_;
  VehicleState state_;
  VehicleCommand latest_, applied_;
  std::vector<VehicleCommand> in_flight_;  // ring of latency_frames commands, oldest at next_
  std::size_t next_ = 0;
};

}  // namespace divertrack
