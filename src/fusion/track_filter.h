// A constant-velocity Kalman filter over the diver's centre, with a smoothed box size.
#pragma once

namespace divertrack {

struct TrackFilterParams {
  double position_noise = 0.1;   // measurement sigma as a fraction of the box size
  double acceleration = 1000.0;  // process noise: sigma of acceleration, px/s^2 per 1000 px
  double size_smoothing = 0.3;   // time constant of the box size, seconds
  // The gate never opens wider than this fraction of the frame diagonal (one sigma of the
  // prediction), however long the track coasts: a coasting track must not sweep the frame
  // and latch onto a distractor.
  double max_gate_sigma = 0.05;
  // The body's velocity is the filter's averaged with this time constant, seconds, over the
  // frames it is updated on (from rest when a track starts): about a kick period, over which
  // a fin's swing about the body averages out.
  double body_velocity_time = 0.7;
};

// State x = [cx, cy, vx, vy] in pixels and pixels per second; each axis is filtered on its
// own (they are independent under this model), so the covariance is two 2x2 blocks.
class TrackFilter {
 public:
  void Init(double cx, double cy, double w, double h, double frame_diagonal,
            const TrackFilterParams &params);
  // Advances the state by dt seconds (no measurement).
  void Predict(double dt);
  // Squared Mahalanobis distance of a measured centre from the predicted one.
  double Distance2(double cx, double cy, double w, double h) const;
  // Folds in a measured centre and box (call after Predict for this frame).
  void Update(double cx, double cy, double w, double h, double dt);
  // Where the diver most likely is after frames without a measurement: the filter's centre
  // at the last measurement moved on at the body's velocity. The fins are what is measured,
  // and their centroid swings with the kick (a flutter kick sweeps them up and down), so the
  // filter's own prediction carries on the swing as often as the swim. The filter keeps
  // predicting with its velocity, for the gate: the diver seen again is looked for up to
  // there.
  double BodyCx() const { return measured_x_ + body_vx_ * since_measurement_; }
  double BodyCy() const { return measured_y_ + body_vy_ * since_measurement_; }
  double body_vx() const { return body_vx_; }
  double body_vy() const { return body_vy_; }
  // Probability that the diver's centre lies inside the box around the estimate. The spread
  // per axis is the covariance plus the distance predicted since the last measurement: once
  // evidence stops, the velocity is in doubt by its own size (a diver who stops kicking has
  // often stopped or turned), so a fast coast loses the diver sooner than a slow one.
  double CentreInBoxProbability() const;

  double cx() const { return x_[0]; }
  double cy() const { return y_[0]; }
  double vx() const { return x_[1]; }
  double vy() const { return y_[1]; }
  double width() const { return w_; }
  double height() const { return h_; }

 private:
  void PredictAxis(double *s, double *c, double dt) const;
  static void UpdateAxis(double *s, double *c, double z, double r);
  double MeasurementVariance(double w, double h) const;

  TrackFilterParams params_;
  double x_[2] = {0, 0}, y_[2] = {0, 0};                  // position, velocity per axis
  double measured_x_ = 0, measured_y_ = 0;                // position after the last measurement
  double body_vx_ = 0, body_vy_ = 0;                      // velocity averaged over a kick period
  double since_measurement_ = 0;                          // seconds predicted since then
  double cx_cov_[3] = {0, 0, 0}, cy_cov_[3] = {0, 0, 0};  // var(p), cov(p, v), var(v)
  double w_ = 0, h_ = 0;
  double accel_ = 400.0;
  double max_gate_variance_ = 1e12;
};

}  // namespace divertrack
