#include "fusion/track_filter.h"

#include <algorithm>
#include <cmath>

namespace divertrack {

void TrackFilter::Init(double cx, double cy, double w, double h, double frame_diagonal,
                       const TrackFilterParams &params) {
  params_ = params;
  accel_ = params.acceleration * frame_diagonal / 1000.0;
  max_gate_variance_ = std::pow(params.max_gate_sigma * frame_diagonal, 2);
  x_[0] = cx;
  y_[0] = cy;
  x_[1] = y_[1] = 0.0;
  measured_x_ = cx;
  measured_y_ = cy;
  body_vx_ = body_vy_ = 0.0;
  since_measurement_ = 0.0;
  w_ = w;
  h_ = h;
  const double r = MeasurementVariance(w, h);
  // Unknown velocity at first: a diver can cross a tenth of the frame per second.
  const double v = 0.1 * frame_diagonal;
  for (double *c : {cx_cov_, cy_cov_}) {
    c[0] = r;
    c[1] = 0.0;
    c[2] = v * v;
  }
}

double TrackFilter::MeasurementVariance(double w, double h) const {
  const double s = params_.position_noise * std::max(8.0, 0.5 * (w + h));
  return s * s;
}

void TrackFilter::PredictAxis(double *s, double *c, double dt) const {
  s[0] += dt * s[1];
  // P = F P F^T + Q with F = [1 dt; 0 1] and white-acceleration Q.
  const double q = accel_ * accel_;
  const double p00 = c[0] + 2 * dt * c[1] + dt * dt * c[2] + q * dt * dt * dt * dt / 4;
  const double p01 = c[1] + dt * c[2] + q * dt * dt * dt / 2;
  const double p11 = c[2] + q * dt * dt;
  c[0] = p00;
  c[1] = p01;
  c[2] = p11;
}

void TrackFilter::UpdateAxis(double *s, double *c, double z, double r) {
  const double innovation = z - s[0];
  const double sv = c[0] + r;
  const double k0 = c[0] / sv, k1 = c[1] / sv;
  s[0] += k0 * innovation;
  s[1] += k1 * innovation;
  const double p00 = (1 - k0) * c[0];
  const double p01 = (1 - k0) * c[1];
  const double p11 = c[2] - k1 * c[1];
  c[0] = p00;
  c[1] = p01;
  c[2] = p11;
}

void TrackFilter::Predict(double dt) {
  if (!(dt > 0.0))
    return;
  PredictAxis(x_, cx_cov_, dt);
  PredictAxis(y_, cy_cov_, dt);
  since_measurement_ += dt;
}

double TrackFilter::Distance2(double cx, double cy, double w, double h) const {
  const double r = MeasurementVariance(w, h);
  const double dx = cx - x_[0], dy = cy - y_[0];
  return dx * dx / (std::min(cx_cov_[0], max_gate_variance_) + r) +
         dy * dy / (std::min(cy_cov_[0], max_gate_variance_) + r);
}

void TrackFilter::Update(double cx, double cy, double w, double h, double dt) {
  const double r = MeasurementVariance(w, h);
  UpdateAxis(x_, cx_cov_, cx, r);
  UpdateAxis(y_, cy_cov_, cy, r);
  measured_x_ = x_[0];
  measured_y_ = y_[0];
  since_measurement_ = 0.0;
  const double body_alpha = params_.body_velocity_time > 0.0
                                ? 1.0 - std::exp(-std::max(dt, 1e-3) / params_.body_velocity_time)
                                : 1.0;
  body_vx_ += body_alpha * (x_[1] - body_vx_);
  body_vy_ += body_alpha * (y_[1] - body_vy_);
  const double alpha = params_.size_smoothing > 0.0
                           ? 1.0 - std::exp(-std::max(dt, 1e-3) / params_.size_smoothing)
                           : 1.0;
  w_ += alpha * (w - w_);
  h_ += alpha * (h - h_);
}

double TrackFilter::CentreInBoxProbability() const {
  // P(|error| < half the box) for a zero-mean Gaussian error, per axis (independent axes).
  const auto inside = [](double half_size, double variance, double drift) {
    const double spread = std::sqrt(variance + drift * drift);
    return spread > 0.0 ? std::erf(half_size / (std::sqrt(2.0) * spread)) : 1.0;
  };
  return inside(0.5 * w_, cx_cov_[0], x_[0] - measured_x_) *
         inside(0.5 * h_, cy_cov_[0], y_[0] - measured_y_);
}

}  // namespace divertrack
