// The diver: where they are and how they move (a closed-form function of time, so any frame
// can be rendered alone), and their body as convex solids ready to draw. The flutter kick:
// each leg swings at the hip with the knee and fin blade following, the two legs in antiphase
// at kick-frequency with slow random wander of frequency and amplitude. Seen from behind, the
// fins' height in the image and their visible area oscillate.
#pragma once

#include <array>
#include <vector>

#include "scene/diver_route.h"
#include "scene/scene_config.h"
#include "scene/scene_geometry.h"
#include "scene/scene_random.h"

namespace divertrack {

struct DiverPose {
  Vec3 hips;             // world position of the hips, m
  double yaw = 0;        // heading: 0 swims straight away from the camera, +pi/2 to the right
  double pitch = 0;      // body pitch, + head up
  double roll = 0;       // body roll, + right shoulder down
  double phase = 0;      // kick phase, radians
  double amplitude = 0;  // kick envelope 0..1 (0 gliding)
  bool kicking = false;  // the fins oscillate (amplitude above a third of a normal kick)
  // Per leg (0 left, 1 right): hip swing, knee bend, fin blade flex, radians.
  double hip[2] = {}, knee[2] = {}, flex[2] = {};
};

enum class DiverPartKind { kBody, kFin };

struct DiverPart {
  std::vector<Vec3> pts;
  Albedo albedo;
  double light = 1.0;  // shading: 1 for top surfaces
  double order = 0.0;  // painter's order: larger is drawn first (distance plus a bias)
  DiverPartKind kind = DiverPartKind::kBody;
};

// Which diver of the scene a model is: the one the scene is about, or (route and buddy) the
// buddy beside them.
enum class DiverRole { kLead, kBuddy };

class DiverModel {
 public:
  // `half_view` is tan of half the horizontal field of view: exits and crossings use it.
  void Configure(const SceneConfig &config, double half_view, DiverRole role = DiverRole::kLead);
  DiverPose Pose(double t) const;
  // Fills `parts` (reusing its storage) with the diver's solids for `pose`, unsorted.
  void Build(const DiverPose &pose, std::vector<DiverPart> *parts) const;
  // The route when config.route is set (empty otherwise).
  const DiverRoute &route() const { return route_; }

 private:
  // The kick at time t with this envelope (0 gliding, 1 a normal kick): phase, amplitude,
  // limbs, the roll and bob it gives the body.
  void Kick(double t, double envelope, DiverPose *p) const;
  // The pose on the route (config.route).
  DiverPose RoutePose(double t) const;
  // Where the buddy's hips are at t: beside the route, crossing behind now and then, clear of
  // the boulders.
  Vec3 BuddyHips(double t) const;

  SceneConfig config_;
  double half_view_ = 0.7;
  SmoothSignal freq_wander_, amp_wander_, dist_wander_, x_wander_, y_wander_, yaw_wander_,
      pitch_wander_;
  OnOffSchedule glide_, exit_;
  DiverRoute route_;
  DiverRole role_ = DiverRole::kLead;
  OnOffSchedule side_;       // the buddy: on the right while on, on the left while off
  double kick_scale_ = 1.0;  // the buddy kicks at its own pace
  Albedo suit_{0.035f, 0.035f, 0.04f}, bcd_{0.06f, 0.06f, 0.07f}, tank_{0.45f, 0.45f, 0.46f};
};

}  // namespace divertrack
