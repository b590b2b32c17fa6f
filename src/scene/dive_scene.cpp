#include "scene/dive_scene.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace divertrack {

namespace {
constexpr double kHalfFov = 35.0 * M_PI / 180.0;  // 70 degrees across, a typical dive housing
constexpr int kMinSize = 16;

Box ClipBox(const cv::Rect2f &r, int w, int h) {
  Box b;
  if (r.width <= 0 && r.height <= 0)
    return b;
  const int x0 = std::max(0, int(std::floor(r.x))), y0 = std::max(0, int(std::floor(r.y)));
  const int x1 = std::min(w, int(std::ceil(r.x + r.width)));
  const int y1 = std::min(h, int(std::ceil(r.y + r.height)));
  if (x1 <= x0 || y1 <= y0)
    return b;
  return {x0, y0, x1 - x0, y1 - y0};
}

// How far ahead of the camera, along its heading, a world point is (its z for the fixed camera).
double DistanceAhead(const SceneCamera &cam, const Vec3 &p) {
  if (!cam.posed)
    return p.z;
  const Vec3 d = p - cam.position;
  return d.x * cam.sin_yaw + d.z * cam.cos_yaw;
}

// Whether the segment from `eye` to `p` passes through the boulder (an ellipsoid; its half
// under the floor never lies between two points above it).
bool Hides(const RouteBoulder &b, const Vec3 &eye, const Vec3 &p) {
  auto unit = [&](const Vec3 &w) {
    return Vec3{(w.x - b.centre.x) / b.radius, (w.y - b.centre.y) / b.height,
                (w.z - b.centre.z) / b.radius};
  };
  const Vec3 a = unit(eye), d = unit(p) - a;
  const double dd = Dot(d, d);
  if (dd < 1e-12)
    return false;
  const double s = std::clamp(-Dot(a, d) / dd, 0.0, 1.0);
  const Vec3 closest = a + d * s;
  return Dot(closest, closest) < 1.0;
}

bool CameraInside(const RouteBoulder &b, const Vec3 &eye) {
  const double dx = (eye.x - b.centre.x) / (b.radius + 0.3);
  const double dy = (eye.y - b.centre.y) / (b.height + 0.3);
  const double dz = (eye.z - b.centre.z) / (b.radius + 0.3);
  return dx * dx + dy * dy + dz * dz < 1.0;
}

// Whether a boulder is drawn, and so hides what is behind it: not from inside it, nor beyond
// the range at which the water hides it anyway.
bool Drawn(const RouteBoulder &b, const Vec3 &eye) {
  constexpr double kFarthest = 40.0;  // m
  return Norm(b.centre - eye) - b.radius <= kFarthest && !CameraInside(b, eye);
}

cv::Rect2f Union(const cv::Rect2f &a, const cv::Rect2f &b) {
  if (a.width <= 0 && a.height <= 0)
    return b;
  if (b.width <= 0 && b.height <= 0)
    return a;
  const float x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
  const float x1 = std::max(a.x + a.width, b.x + b.width);
  const float y1 = std::max(a.y + a.height, b.y + b.height);
  return {x0, y0, x1 - x0, y1 - y0};
}
}  // namespace

bool operator==(const SceneConfig &a, const SceneConfig &b) {
  return a.seed == b.seed && a.diver == b.diver && a.kick_frequency == b.kick_frequency &&
         a.kick_jitter == b.kick_jitter && a.fin_color == b.fin_color && a.lateral == b.lateral &&
         a.turning == b.turning && a.glide == b.glide && a.exit == b.exit &&
         a.distance == b.distance && a.distance_swing == b.distance_swing && a.route == b.route &&
         a.buddy == b.buddy && a.backdrop == b.backdrop && a.depth == b.depth &&
         a.turbidity == b.turbidity && a.coral == b.coral && a.plant == b.plant &&
         a.kelp == b.kelp && a.plant_frequency == b.plant_frequency &&
         a.plant_color == b.plant_color && a.fish == b.fish && a.fish_color == b.fish_color &&
         a.surge == b.surge && a.surge_frequency == b.surge_frequency && a.flicker == b.flicker &&
         a.snow == b.snow && a.caustics == b.caustics && a.caustic_style == b.caustic_style &&
         a.shimmer == b.shimmer && a.noise == b.noise && a.blocking == b.blocking;
}

bool DiveScene::Configure(const SceneConfig &config, int width, int height, int fps_n, int fps_d) {
  if (width < kMinSize || height < kMinSize)
    return false;
  fps_n_ = fps_n > 0 && fps_d > 0 ? fps_n : 30.0;
  fps_d_ = fps_n > 0 && fps_d > 0 ? fps_d : 1.0;
  if (configured_ && config == config_ && width == width_ && height == height_)
    return true;

  config_ = config;
  width_ = width;
  height_ = height;
  focal_ = 0.5 * width / std::tan(kHalfFov);
  layout_ = LayoutFor(config);
  optics_.Configure(config);
  effects_.Configure(config, layout_, width, height);
  diver_.Configure(config, std::tan(kHalfFov));
  has_buddy_ = config.diver && config.route && config.buddy;
  if (has_buddy_)
    buddy_.Configure(config, std::tan(kHalfFov), DiverRole::kBuddy);
  distractors_.Configure(config, layout_, std::tan(kHalfFov), double(width) / height);
  SceneRng rng(config.seed, 909);
  surge_wander_ = SmoothSignal(rng, 0.03, 0.1);
  surge_phase_ = rng.Uniform(0, 2 * M_PI);

  // The background is rendered with a margin so that surge can move the view over it.
  margin_ = config.surge ? int(std::ceil(0.09 * height)) + 2 : 0;
  background_.create(height + 2 * margin_, width + 2 * margin_, CV_8UC3);
  background_surface_.create(background_.size(), CV_8UC1);
  SceneCamera bg_cam;
  bg_cam.f = focal_;
  bg_cam.cx = 0.5 * width_;
  bg_cam.cy = 0.5 * height_;
  bg_cam.SetPitch(layout_.pitch);
  bg_cam.cx += margin_;
  bg_cam.cy += margin_;
  RenderSeafloor(config, layout_, optics_, bg_cam, background_, background_surface_);
  canvas_.create(height, width, CV_8UC3);
  surface_.create(height, width, CV_8UC1);
  configured_ = true;
  return true;
}

void DiveScene::SurgeAt(double t, double *dx, double *dy, double *dz) const {
  *dx = *dy = *dz = 0.0;
  if (!config_.surge)
    return;
  // The vehicle heaves and pitches with the swell: the view bobs mostly vertically, with
  // some sway and fore-aft surge, at the swell frequency (which wanders a little).
  const double w = 2.0 * M_PI * std::clamp(config_.surge_frequency, 0.05, 2.0);
  const double ph = w * t + 0.8 * surge_wander_.Integral(t) + surge_phase_;
  *dy = 0.07 * height_ * std::sin(ph);
  *dx = 0.025 * width_ * std::sin(0.7 * ph + 1.3);
  *dz = 0.25 * std::sin(ph + 0.9);
}

SceneCamera DiveScene::FrameCamera(double dx, double dy) const {
  SceneCamera cam;
  cam.f = focal_;
  cam.cx = 0.5 * width_ + dx;
  cam.cy = 0.5 * height_ + dy;
  cam.SetPitch(layout_.pitch);
  if (posed_)
    cam.SetPose(pose_position_, pose_yaw_);
  return cam;
}

void DiveScene::SetCameraPose(const Vec3 &position, double yaw) {
  posed_ = true;
  pose_position_ = position;
  pose_yaw_ = yaw;
}

Box DiveScene::VisibleBox(const std::vector<DiverPart> &parts, const SceneCamera &cam,
                          Box *fins_box) {
  cv::Rect2f all, fins;
  const bool boulders = !diver_.route().boulders().empty();
  for (const DiverPart &p : parts) {
    if (boulders)
      Unoccluded(cam, p.pts, &visible_pts_);
    const cv::Rect2f b = ProjectBounds(cam, boulders ? visible_pts_ : p.pts, &scratch_);
    all = Union(all, b);
    if (p.kind == DiverPartKind::kFin)
      fins = Union(fins, b);
  }
  if (fins_box)
    *fins_box = ClipBox(fins, width_, height_);
  return ClipBox(all, width_, height_);
}

SceneTruth DiveScene::ComputeTruth(const DiverPose &pose, const DiverPose &buddy,
                                   const SceneCamera &cam) {
  SceneTruth truth;
  truth.camera = cam.position;
  truth.camera_yaw = posed_ ? pose_yaw_ : 0.0;
  if (!config_.diver)
    return truth;
  truth.distance = DistanceAhead(cam, pose.hips);
  truth.hips = pose.hips;
  truth.heading = pose.yaw;
  truth.diver = VisibleBox(parts_, cam, &truth.fins);
  truth.visible = !truth.diver.empty();
  truth.kicking = pose.kicking && !truth.fins.empty();
  if (has_buddy_) {
    truth.has_buddy = true;
    truth.buddy = VisibleBox(buddy_parts_, cam, nullptr);
    truth.buddy_visible = !truth.buddy.empty();
    truth.buddy_hips = buddy.hips;
    truth.buddy_heading = buddy.yaw;
  }
  return truth;
}

void DiveScene::Poses(double t, double dz, DiverPose *lead, DiverPose *buddy) const {
  *lead = diver_.Pose(t);
  lead->hips.z += dz;
  if (has_buddy_) {
    *buddy = buddy_.Pose(t);
    buddy->hips.z += dz;
  }
}

void DiveScene::Unoccluded(const SceneCamera &cam, const std::vector<Vec3> &pts,
                           std::vector<Vec3> *out) {
  out->clear();
  for (const Vec3 &p : pts) {
    bool hidden = false;
    for (const RouteBoulder &b : diver_.route().boulders())
      if (Drawn(b, cam.position) && Hides(b, cam.position, p)) {
        hidden = true;
        break;
      }
    if (!hidden)
      out->push_back(p);
  }
}

void DiveScene::AddDiver(const std::vector<DiverPart> &parts, int group, const SceneCamera &cam,
                         size_t *used) {
  for (const DiverPart &p : parts) {
    if (drawables_.size() <= *used)
      drawables_.resize(*used + 1);
    Drawable &d = drawables_[(*used)++];
    d.pts = p.pts;  // reuses d.pts' capacity
    Vec3 c;
    for (const Vec3 &q : p.pts)
      c = c + q;
    const double range = Norm(c * (1.0 / double(std::max<size_t>(1, p.pts.size()))) - cam.position);
    d.color = optics_.Shade(p.albedo, range, 0.6 * p.light);
    d.highlight = optics_.Shade(p.albedo, range, 1.15 * p.light);
    d.shaded = p.kind == DiverPartKind::kBody;
    d.range = range + p.order;
    d.surface = 180.0 * effects_.solid_caustics() * optics_.Transmission(range) * p.light;
    d.group = group;
  }
}

void DiveScene::BuildBoulders(const SceneCamera &cam, size_t *used) {
  // Weathered rock, darker than the sand; the camera of a vehicle that drives into one sees
  // through it (a real one would rise over it).
  constexpr Albedo kRock{0.24f, 0.22f, 0.18f};
  for (const RouteBoulder &b : diver_.route().boulders()) {
    if (!Drawn(b, cam.position))
      continue;
    const double range = Norm(b.centre - cam.position);
    if (drawables_.size() <= *used)
      drawables_.resize(*used + 1);
    Drawable &d = drawables_[(*used)++];
    d.pts.clear();
    AddEllipsoid(b.centre, Vec3{1, 0, 0}, Vec3{0, 0, 1}, Vec3{0, -1, 0}, b.radius, b.radius,
                 b.height, &d.pts);
    for (Vec3 &q : d.pts)  // the half under the floor flattened onto it: the rock's footprint
      q.y = std::min(q.y, b.centre.y);
    d.color = optics_.Shade(kRock, range, 0.6 * 0.8);
    d.highlight = optics_.Shade(kRock, range, 1.15 * 0.8);
    d.shaded = true;
    d.range = range;
    d.surface = 180.0 * effects_.solid_caustics() * optics_.Transmission(range) * 0.8;
    d.group = -1;  // static: the floor behind it was not blurred either
  }
}

SceneTruth DiveScene::Truth(int64_t frame) {
  const double t = TimeOf(frame);
  double dx, dy, dz;
  SurgeAt(t, &dx, &dy, &dz);
  DiverPose pose, buddy;
  Poses(t, dz, &pose, &buddy);
  if (config_.diver)
    diver_.Build(pose, &parts_);
  if (has_buddy_)
    buddy_.Build(buddy, &buddy_parts_);
  return ComputeTruth(pose, buddy, FrameCamera(dx, dy));
}

const cv::Mat &DiveScene::RenderRgb(int64_t frame, SceneTruth *truth) {
  const double t = TimeOf(frame);
  double dx, dy, dz;
  SurgeAt(t, &dx, &dy, &dz);
  const SceneCamera cam = FrameCamera(dx, dy);

  // Background (moved with the view under surge) and its caustics weight; from a moving
  // camera, rendered afresh from where it is.
  if (posed_) {
    RenderSeafloor(config_, layout_, optics_, cam, canvas_, surface_);
  } else if (margin_ == 0) {
    background_.copyTo(canvas_);
    background_surface_.copyTo(surface_);
  } else {
    const cv::Matx23d m(1, 0, margin_ - dx, 0, 1, margin_ - dy);
    cv::warpAffine(background_, canvas_, m, canvas_.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                   cv::BORDER_REPLICATE);
    const int ox = std::clamp(int(std::lround(margin_ - dx)), 0, 2 * margin_);
    const int oy = std::clamp(int(std::lround(margin_ - dy)), 0, 2 * margin_);
    background_surface_(cv::Rect(ox, oy, width_, height_)).copyTo(surface_);
  }
  effects_.ApplyShimmer(t, cam, optics_, canvas_, surface_);

  // This frame's solids: the divers' parts, the plant's segments, the fish.
  size_t used = 0;
  DiverPose pose, buddy;
  Poses(t, dz, &pose, &buddy);
  if (config_.diver) {
    diver_.Build(pose, &parts_);
    AddDiver(parts_, 0, cam, &used);
  }
  if (has_buddy_) {
    buddy_.Build(buddy, &buddy_parts_);
    AddDiver(buddy_parts_, Distractors::kBuddyGroup, cam, &used);
  }
  distractors_.Build(t, optics_, cam.position, &drawables_, &used);
  BuildBoulders(cam, &used);

  order_.resize(used);
  for (size_t i = 0; i < used; ++i)
    order_[i] = i;
  std::stable_sort(order_.begin(), order_.end(),
                   [&](size_t a, size_t b) { return drawables_[a].range > drawables_[b].range; });
  group_bounds_.assign(Distractors::kGroups, cv::Rect2f());
  cv::Rect2f bounds;
  for (size_t i : order_) {
    const Drawable &d = drawables_[i];
    if (d.shaded)
      FillShadedSolid(canvas_, cam, d.pts, d.color, d.highlight, &scratch_, &bounds);
    else
      FillSolid(canvas_, cam, d.pts, d.color, &scratch_, &bounds);
    if (d.surface > 0.0)
      FillSolid(surface_, cam, d.pts, cv::Scalar(d.surface), &scratch_, &bounds);
    if (d.group < 0)
      continue;
    const size_t g = std::min<size_t>(size_t(d.group), group_bounds_.size() - 1);
    group_bounds_[g] = Union(group_bounds_[g], bounds);
  }

  // The water softens moving objects as it softened the background, more with distance.
  // A diver behind the camera (a vehicle that drove past them) gets the least blur, never a
  // negative one: cv::GaussianBlur throws on it, and the other groups (fish, the buddy) are
  // still drawn.
  const double sigma = 0.5 + 1.2 * std::clamp(config_.turbidity, 0.0, 1.0) *
                                 std::clamp(DistanceAhead(cam, pose.hips) / 4.0 + 0.5, 0.0, 2.0);
  const int pad = int(std::ceil(3.0 * sigma)) + 1;
  for (const cv::Rect2f &g : group_bounds_) {
    if (g.width <= 0 || g.height <= 0)
      continue;
    const Box b = ClipBox(cv::Rect2f(g.x - pad, g.y - pad, g.width + 2 * pad, g.height + 2 * pad),
                          width_, height_);
    if (b.width < 3 || b.height < 3)
      continue;
    cv::Mat roi = canvas_(cv::Rect(b.x, b.y, b.width, b.height));
    cv::GaussianBlur(roi, roi, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
  }

  effects_.ApplyLight(t, dx, dy, cam, surface_, canvas_);
  distractors_.DrawSnow(t, cam, optics_, canvas_);
  effects_.ApplyNoise(frame, canvas_);
  effects_.ApplyBlocking(frame, canvas_);

  if (truth)
    *truth = ComputeTruth(pose, buddy, cam);
  return canvas_;
}

SceneTruth DiveScene::Render(int64_t frame, const ImageOut &out) {
  SceneTruth truth;
  const cv::Mat &rgb = RenderRgb(frame, &truth);
  ImageOut o = out;
  o.width = std::min(out.width > 0 ? out.width : width_, width_);
  o.height = std::min(out.height > 0 ? out.height : height_, height_);
  WriteImage(rgb, o);
  return truth;
}

}  // namespace divertrack
