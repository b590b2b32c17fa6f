#include "scene/scene_geometry.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace divertrack {

namespace {
constexpr int kRing = 12;  // samples around a cross-section
constexpr int kRings = 7;  // cross-sections along an axis
constexpr int kShift = 4;  // fixed-point bits for sub-pixel polygon vertices
}  // namespace

void AddEllipsoid(Vec3 c, Vec3 ea, Vec3 eb, Vec3 ed, double a, double b, double d,
                  std::vector<Vec3> *pts) {
  for (int i = 0; i < kRings; ++i) {
    const double th = M_PI * (i + 0.5) / kRings;  // polar angle along ed
    const double z = std::cos(th), rr = std::sin(th);
    for (int j = 0; j < kRing; ++j) {
      const double ph = 2.0 * M_PI * j / kRing;
      pts->push_back(c + ea * (a * rr * std::cos(ph)) + eb * (b * rr * std::sin(ph)) +
                     ed * (d * z));
    }
  }
  pts->push_back(c + ed * d);
  pts->push_back(c - ed * d);
}

void AddCapsule(Vec3 p0, Vec3 p1, double r0, double r1, Vec3 side, std::vector<Vec3> *pts) {
  Vec3 axis = p1 - p0;
  const double len = Norm(axis);
  if (len < 1e-9)
    return;
  axis = axis * (1.0 / len);
  Vec3 e1 = side - axis * Dot(side, axis);
  const double n1 = Norm(e1);
  if (n1 < 1e-9) {
    e1 = std::fabs(axis.x) < 0.9 ? Cross(axis, Vec3{1, 0, 0}) : Cross(axis, Vec3{0, 1, 0});
  }
  e1 = e1 * (1.0 / Norm(e1));
  const Vec3 e2 = Cross(axis, e1);
  for (int i = 0; i < 2; ++i) {
    const Vec3 c = i == 0 ? p0 : p1;
    const double r = i == 0 ? r0 : r1;
    for (int j = 0; j < kRing; ++j) {
      const double ph = 2.0 * M_PI * j / kRing;
      pts->push_back(c + e1 * (r * std::cos(ph)) + e2 * (r * std::sin(ph)));
    }
    // Rounded end: a smaller ring and the pole beyond the end.
    const double sgn = i == 0 ? -1.0 : 1.0;
    for (int j = 0; j < kRing; j += 2) {
      const double ph = 2.0 * M_PI * j / kRing;
      pts->push_back(c + axis * (sgn * 0.6 * r) + e1 * (0.75 * r * std::cos(ph)) +
                     e2 * (0.75 * r * std::sin(ph)));
    }
    pts->push_back(c + axis * (sgn * r));
  }
}

static bool ProjectAll(const SceneCamera &cam, const std::vector<Vec3> &pts, HullScratch *s) {
  s->projected.clear();
  cv::Point2f p;
  for (const Vec3 &w : pts)
    if (cam.Project(w, &p))
      s->projected.push_back(p);
  return s->projected.size() >= 3;
}

void FillSolid(cv::Mat &img, const SceneCamera &cam, const std::vector<Vec3> &pts,
               const cv::Scalar &color, HullScratch *s, cv::Rect2f *bounds) {
  *bounds = cv::Rect2f();
  if (!ProjectAll(cam, pts, s))
    return;
  cv::convexHull(s->projected, s->hull, false, true);
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  s->fixed.clear();
  const float scale = float(1 << kShift);
  for (const cv::Point2f &q : s->hull) {
    x0 = std::min(x0, q.x), y0 = std::min(y0, q.y);
    x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
    // Far-off vertices would overflow the fixed-point coordinates.
    const float qx = std::clamp(q.x, -4.0f * img.cols, 5.0f * img.cols);
    const float qy = std::clamp(q.y, -4.0f * img.rows, 5.0f * img.rows);
    s->fixed.emplace_back(cvRound(qx * scale), cvRound(qy * scale));
  }
  *bounds = cv::Rect2f(x0, y0, x1 - x0, y1 - y0);
  if (x1 < 0 || y1 < 0 || x0 >= img.cols || y0 >= img.rows)
    return;
  cv::fillConvexPoly(img, s->fixed.data(), int(s->fixed.size()), color, cv::LINE_AA, kShift);
}

void FillShadedSolid(cv::Mat &img, const SceneCamera &cam, const std::vector<Vec3> &pts,
                     const cv::Scalar &color, const cv::Scalar &highlight, HullScratch *s,
                     cv::Rect2f *bounds) {
  FillSolid(img, cam, pts, color, s, bounds);
  if (bounds->width <= 0 || pts.empty())
    return;
  Vec3 c;
  for (const Vec3 &p : pts)
    c = c + p;
  c = c * (1.0 / double(pts.size()));
  // Pull the upper half towards the topmost sample: the cap hugs the lit top and leaves the
  // shadow at the bottom.
  Vec3 top = pts[0];
  for (const Vec3 &p : pts)
    if (p.y < top.y)
      top = p;
  s->cap.clear();
  for (const Vec3 &p : pts)
    if (p.y <= c.y)
      s->cap.push_back(top + (p - top) * 0.85);
  if (s->cap.size() < 3)
    return;
  cv::Rect2f cap_bounds;
  FillSolid(img, cam, s->cap, highlight, s, &cap_bounds);
}

cv::Rect2f ProjectBounds(const SceneCamera &cam, const std::vector<Vec3> &pts, HullScratch *s) {
  if (!ProjectAll(cam, pts, s))
    return cv::Rect2f();
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  for (const cv::Point2f &q : s->projected) {
    x0 = std::min(x0, q.x), y0 = std::min(y0, q.y);
    x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
  }
  return cv::Rect2f(x0, y0, x1 - x0, y1 - y0);
}

}  // namespace divertrack
