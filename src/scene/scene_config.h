// What a synthetic dive scene contains: the parameters of divertestsrc as a plain struct, and
// the scenario presets, each a documented bundle of those parameters.
#pragma once

#include <cstdint>

namespace divertrack {

enum class Scenario {
  kOpenWater,
  kPool,
  kReef,
  kSurge,
  kGlide,
  kLateral,
  kExit,
  kEmpty,
  kCausticPool,
  kNearHue,
  kReefEmpty,
};

// What lies behind the diver: the optics and the floor.
enum class Backdrop { kOpenWater, kPool, kReef };

// Navy (a dark blue-cyan) is the fin that disappears into a pool or blue water: seen through
// it, its hue is within 10 degrees of the water's around it; teal does so in greener water.
enum class FinColor { kYellow, kOrange, kBlue, kBlack, kWhite, kNavy, kTeal };

// How the caustic network on lit surfaces is made. kSoft: broad screen-space ripples (the
// original look). kSharp: the focusing of sunlight by a wave field on the surface, projected
// on the floor: thin, bright, high-contrast lines in 0.3-1 m cells that move with the waves.
enum class CausticStyle { kSoft, kSharp };

// What colour the plant and the kelp are: kOlive, the seed's olive/brown/green; kFin, the
// fin colour (golden kelp and weed can read as yellow fins).
enum class PlantColor { kOlive, kFin };

// kMixed: silver, grey, blue-grey, dark and yellowish fish by seed; kYellow: every fish the
// yellow of yellow fin paint (yellow tangs, butterflyfish).
enum class FishColor { kMixed, kYellow };

// Linear reflectance 0..1 per channel.
struct Albedo {
  float r, g, b;
};

// The fin colours as painted (above water, 8-bit sRGB-ish) and their reflectance.
// yellow #F2D21E, orange #F0641E, blue #1E50C8, black #1C1C1E, white #EBEBE6,
// navy #145C6E, teal #148C82.
Albedo FinAlbedo(FinColor color);

struct SceneConfig {
  uint32_t seed = 0;

  // The diver. `diver` false is an empty scene (distractors only).
  bool diver = true;
  double kick_frequency = 1.4;  // Hz, mean flutter-kick frequency
  double kick_jitter = 0.08;    // relative slow wander of frequency (and of amplitude, x2)
  FinColor fin_color = FinColor::kYellow;
  bool lateral = false;         // crosses the view side-on instead of swimming away
  bool turning = false;         // the heading wanders up to +-60 degrees from straight away
  bool glide = false;           // kicking pauses for seconds now and then
  bool exit = false;            // the diver leaves the view for seconds now and then
  double distance = 3.5;        // m, camera to the diver's hips (mean)
  double distance_swing = 1.0;  // m, slow approach/recede amplitude around `distance`
  // The diver swims a long route through the world (scene/diver_route.h: turns to 180 degrees,
  // depth and speed changes, pauses, glides, rocks), starting `distance` ahead of the first
  // frame's camera, instead of keeping ahead of the camera; lateral, turning, glide, exit and
  // distance_swing then do not apply. For a camera that follows (divertestsrc's vehicle).
  bool route = false;
  // With route: a second diver, the first one's buddy, swims the route beside them, 1.2 m to
  // one side, and every 25-50 s crosses to the other side behind them (between them and a
  // follower), dropping back as buddies do; same fin colour. Truth and scoring follow the
  // first diver.
  bool buddy = false;

  // The water.
  Backdrop backdrop = Backdrop::kOpenWater;
  double depth = 12.0;      // m below the surface: red is absorbed first
  double turbidity = 0.35;  // 0 (pool clear) .. 1 (murky harbour): contrast loss and blur

  // Effects and distractors.
  bool coral = false;            // static sponges/corals of the fin colour on the floor
  bool plant = false;            // a swaying plant (olive/brown) at plant_frequency
  bool kelp = false;             // a kelp bed across the floor swaying in the surge
  double plant_frequency = 1.6;  // Hz, inside the kick band on purpose (plant and kelp)
  PlantColor plant_color = PlantColor::kOlive;
  bool fish = true;  // fish crossing at various distances
  FishColor fish_color = FishColor::kMixed;
  bool surge = false;             // the whole view bobs (camera surge) at surge_frequency
  double surge_frequency = 0.35;  // Hz, 0.2..0.6 is typical of swell
  bool flicker = false;           // global lighting flicker (sun through waves)
  bool snow = true;               // marine snow particles
  bool caustics = true;           // moving bright ripples on lit surfaces (fade with depth)
  CausticStyle caustic_style = CausticStyle::kSoft;
  bool shimmer = false;   // the underside of the surface, glinting, where the view reaches it
  bool noise = true;      // sensor noise
  bool blocking = false;  // codec-like 8x8 blocking
};

// Loads `scenario`'s bundle into `config`, leaving seed and kick frequency/jitter. The fin
// colour is left too, except by the scenarios whose condition it is (caustic-pool, near-hue).
void ApplyScenario(Scenario scenario, SceneConfig *config);

SceneConfig ScenarioConfig(Scenario scenario);

const char *ScenarioName(Scenario scenario);
// The scenario ScenarioName calls `name`; false (and *scenario untouched) for none.
bool ScenarioFromName(const char *name, Scenario *scenario);

}  // namespace divertrack
