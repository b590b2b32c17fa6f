// 3D helpers for the synthetic scene: vectors, the pinhole camera that follows the diver, and
// drawing a convex solid as the filled hull of its projected surface samples.
#pragma once

#include <opencv2/core.hpp>

#include <cmath>
#include <vector>

namespace divertrack {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};
inline Vec3 operator+(Vec3 a, Vec3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vec3 operator-(Vec3 a, Vec3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3 operator*(Vec3 a, double s) {
  return {a.x * s, a.y * s, a.z * s};
}
inline double Dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 Cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double Norm(Vec3 a) {
  return std::sqrt(Dot(a, a));
}

// World: x right, y down, z forward (horizontal). The camera sits at the origin looking along
// z, pitched down by `pitch`; (cx, cy) include the surge offset and any render margin. A camera
// on a moving vehicle (SetPose) sits at `position` instead, turned by `yaw` about the vertical
// (positive to the right, towards +x), then pitched as before.
struct SceneCamera {
  double f = 500, cx = 0, cy = 0;
  double cos_pitch = 1, sin_pitch = 0;
  Vec3 position;
  double cos_yaw = 1, sin_yaw = 0;
  bool posed = false;  // false: at the origin, unturned (the arithmetic of a fixed camera)
  static constexpr double kNear = 0.15;  // m: points closer than this are not drawn

  void SetPitch(double pitch) {
    cos_pitch = std::cos(pitch);
    sin_pitch = std::sin(pitch);
  }
  void SetPose(Vec3 p, double yaw) {
    position = p;
    cos_yaw = std::cos(yaw);
    sin_yaw = std::sin(yaw);
    posed = true;
  }
  // World point to camera coordinates (z = depth along the optical axis).
  Vec3 ToCamera(Vec3 w) const {
    if (posed) {
      const Vec3 d = w - position;
      w = {d.x * cos_yaw - d.z * sin_yaw, d.y, d.x * sin_yaw + d.z * cos_yaw};
    }
    return {w.x, w.y * cos_pitch - w.z * sin_pitch, w.y * sin_pitch + w.z * cos_pitch};
  }
  bool Project(Vec3 w, cv::Point2f *p) const {
    const Vec3 c = ToCamera(w);
    if (c.z < kNear)
      return false;
    *p = cv::Point2f(float(cx + f * c.x / c.z), float(cy + f * c.y / c.z));
    return true;
  }
  // Unit world direction of the ray through pixel (u, v); it starts at `position`.
  Vec3 Ray(double u, double v) const {
    const Vec3 c{(u - cx) / f, (v - cy) / f, 1.0};
    Vec3 w{c.x, c.y * cos_pitch + c.z * sin_pitch, -c.y * sin_pitch + c.z * cos_pitch};
    if (posed)
      w = {w.x * cos_yaw + w.z * sin_yaw, w.y, -w.x * sin_yaw + w.z * cos_yaw};
    return w * (1.0 / Norm(w));
  }
};

// Surface samples of simple solids, appended to `pts` (world coordinates).
// An ellipsoid centred at c with semi-axes a*ea, b*eb, d*ed along the orthonormal ea, eb, ed.
void AddEllipsoid(Vec3 c, Vec3 ea, Vec3 eb, Vec3 ed, double a, double b, double d,
                  std::vector<Vec3> *pts);
// A tapered cylinder with elliptical cross-sections from p0 (radii r0 across x r0*flat) to p1
// (radius r1); `side` fixes the cross-section's first axis. Rounded ends.
void AddCapsule(Vec3 p0, Vec3 p1, double r0, double r1, Vec3 side, std::vector<Vec3> *pts);

// Projects `pts`, fills their convex hull (anti-aliased, sub-pixel) and returns its bounding
// box in `bounds` (empty if nothing projected). Scratch vectors are reused to avoid
// allocating per frame.
struct HullScratch {
  std::vector<cv::Point2f> projected, hull;
  std::vector<cv::Point> fixed;
  std::vector<Vec3> cap;
};
void FillSolid(cv::Mat &img, const SceneCamera &cam, const std::vector<Vec3> &pts,
               const cv::Scalar &color, HullScratch *scratch, cv::Rect2f *bounds);
// As FillSolid, then a lighter cap over the upper half (light comes from the surface): the
// top-half samples pulled 15% towards the topmost one, so the cap stays inside the silhouette.
void FillShadedSolid(cv::Mat &img, const SceneCamera &cam, const std::vector<Vec3> &pts,
                     const cv::Scalar &color, const cv::Scalar &highlight, HullScratch *scratch,
                     cv::Rect2f *bounds);
// Bounding box only (for the truth of parts that are not drawn, e.g. outside the frame).
cv::Rect2f ProjectBounds(const SceneCamera &cam, const std::vector<Vec3> &pts,
                         HullScratch *scratch);

}  // namespace divertrack
