// The scenario presets. Each starts from the open-water defaults and changes what makes it
// that scenario; nothing here is tuned to help a tracker.
#include "scene/scene_config.h"

#include <cstring>

namespace divertrack {

namespace {
// sRGB 8-bit to linear-ish reflectance (gamma 2.2 is close enough for paint).
Albedo FromSrgb(int r, int g, int b) {
  auto lin = [](int v) {
    const float x = float(v) / 255.0f;
    return x * x * (0.6f + 0.4f * x);  // cheap gamma ~2.2, exact at 0 and 1
  };
  return {lin(r), lin(g), lin(b)};
}
}  // namespace

Albedo FinAlbedo(FinColor color) {
  switch (color) {
    case FinColor::kYellow:
      return FromSrgb(242, 210, 30);
    case FinColor::kOrange:
      return FromSrgb(240, 100, 30);
    case FinColor::kBlue:
      return FromSrgb(30, 80, 200);
    case FinColor::kBlack:
      return FromSrgb(28, 28, 30);
    case FinColor::kWhite:
      return FromSrgb(235, 235, 230);
    case FinColor::kNavy:
      return FromSrgb(20, 92, 110);
    case FinColor::kTeal:
      return FromSrgb(20, 140, 130);
  }
  return FromSrgb(242, 210, 30);
}

void ApplyScenario(Scenario scenario, SceneConfig *c) {
  const SceneConfig d;  // the open-water bundle is the defaults
  c->diver = d.diver;
  c->lateral = d.lateral;
  c->turning = d.turning;
  c->glide = d.glide;
  c->exit = d.exit;
  c->distance = d.distance;
  c->distance_swing = d.distance_swing;
  c->backdrop = d.backdrop;
  c->depth = d.depth;
  c->turbidity = d.turbidity;
  c->coral = d.coral;
  c->plant = d.plant;
  c->kelp = d.kelp;
  c->plant_frequency = d.plant_frequency;
  c->plant_color = d.plant_color;
  c->fish = d.fish;
  c->fish_color = d.fish_color;
  c->surge = d.surge;
  c->surge_frequency = d.surge_frequency;
  c->flicker = d.flicker;
  c->snow = d.snow;
  c->caustics = d.caustics;
  c->caustic_style = d.caustic_style;
  c->shimmer = d.shimmer;
  c->noise = d.noise;
  c->blocking = d.blocking;

  switch (scenario) {
    case Scenario::kOpenWater:
      break;
    case Scenario::kPool:
      // Clear chlorinated water over a tiled floor, shallow: strong caustics, no snow or fish.
      c->backdrop = Backdrop::kPool;
      c->depth = 2.5;
      c->turbidity = 0.05;
      c->fish = false;
      c->snow = false;
      c->distance_swing = 1.5;
      break;
    case Scenario::kReef:
      // Shallow reef: fin-coloured sponges, a swaying plant in the kick band, fish, caustics.
      c->backdrop = Backdrop::kReef;
      c->depth = 8.0;
      c->turbidity = 0.3;
      c->coral = true;
      c->plant = true;
      c->turning = true;
      break;
    case Scenario::kSurge:
      // Shallow and rough: the camera bobs, the light flickers, plants sway.
      c->depth = 5.0;
      c->turbidity = 0.45;
      c->surge = true;
      c->flicker = true;
      c->plant = true;
      break;
    case Scenario::kGlide:
      c->glide = true;
      break;
    case Scenario::kLateral:
      c->lateral = true;
      c->distance = 5.0;
      c->distance_swing = 0.5;
      break;
    case Scenario::kExit:
      c->exit = true;
      break;
    case Scenario::kEmpty:
      // Everything that is not a diver: fin-coloured coral, a plant in the kick band, fish,
      // surge and flicker.
      c->diver = false;
      c->backdrop = Backdrop::kReef;
      c->depth = 8.0;
      c->coral = true;
      c->plant = true;
      c->surge = true;
      c->flicker = true;
      break;
    case Scenario::kCausticPool:
      // A shallow pool on a sunny day with a light chop, as in real pool footage: the waves
      // focus the sun into a sharp, bright network on the tiles (fainter on the diver), the
      // surface's underside glints at the top of the view, and the navy fins take the
      // water's hue.
      c->backdrop = Backdrop::kPool;
      c->depth = 1.5;
      c->turbidity = 0.05;
      c->fish = false;
      c->snow = false;
      c->distance_swing = 1.5;
      c->caustic_style = CausticStyle::kSharp;
      c->shimmer = true;
      c->fin_color = FinColor::kNavy;
      break;
    case Scenario::kNearHue:
      // Navy fins in blue open water: seen through the water, the fins' hue is within a few
      // degrees of the water's (they are darker water, not another colour).
      c->fin_color = FinColor::kNavy;
      break;
    case Scenario::kReefEmpty:
      // No diver, as a shallow reef clip: a kelp bed of the fin colour swaying together in
      // the surge at 1.2 Hz, yellow fish, fin-coloured coral, a sharp caustic network.
      c->diver = false;
      c->backdrop = Backdrop::kReef;
      c->depth = 6.0;
      c->turbidity = 0.3;
      c->coral = true;
      c->kelp = true;
      c->plant_frequency = 1.2;
      c->plant_color = PlantColor::kFin;
      c->fish_color = FishColor::kYellow;
      c->caustic_style = CausticStyle::kSharp;
      break;
  }
}

SceneConfig ScenarioConfig(Scenario scenario) {
  SceneConfig c;
  ApplyScenario(scenario, &c);
  return c;
}

const char *ScenarioName(Scenario scenario) {
  switch (scenario) {
    case Scenario::kOpenWater:
      return "open-water";
    case Scenario::kPool:
      return "pool";
    case Scenario::kReef:
      return "reef";
    case Scenario::kSurge:
      return "surge";
    case Scenario::kGlide:
      return "glide";
    case Scenario::kLateral:
      return "lateral";
    case Scenario::kExit:
      return "exit";
    case Scenario::kEmpty:
      return "empty";
    case Scenario::kCausticPool:
      return "caustic-pool";
    case Scenario::kNearHue:
      return "near-hue";
    case Scenario::kReefEmpty:
      return "reef-empty";
  }
  return "?";
}

bool ScenarioFromName(const char *name, Scenario *scenario) {
  for (int i = 0; i <= int(Scenario::kReefEmpty); ++i)
    if (std::strcmp(name, ScenarioName(Scenario(i))) == 0) {
      *scenario = Scenario(i);
      return true;
    }
  return false;
}

}  // namespace divertrack
