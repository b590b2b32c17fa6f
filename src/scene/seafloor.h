// The static part of a dive scene, rendered once per configuration and size: the water body,
// the floor (sand, pool tiles or reef rubble) fading into the haze with distance, and the
// static props on it (reef rocks and corals; sponges of the fin colour when `coral` is set).
#pragma once

#include <opencv2/core.hpp>

#include "scene/scene_config.h"
#include "scene/scene_geometry.h"
#include "scene/water_optics.h"

namespace divertrack {

// Where the floor is relative to the camera.
struct SceneLayout {
  double floor_depth = 4.0;  // m below the camera
  double wall_z = 0.0;       // m ahead: the pool's far wall (0: none)
  double pitch = 0.0;        // camera looks down by this, radians
};
SceneLayout LayoutFor(const SceneConfig &config);

// Smooth lattice noise in [0, 1] and its fractal sum (4 octaves), deterministic per seed.
float ValueNoise(float x, float y, uint32_t seed);
float Fbm(float x, float y, uint32_t seed);

// Renders the background into `rgb` (CV_8UC3, R first) through `cam` (whose principal point
// includes the render margin) and a caustics weight per pixel into `surface` (CV_8UC1: how
// much of the pixel is a lit surface, 0 for open water).
void RenderSeafloor(const SceneConfig &config, const SceneLayout &layout, const WaterOptics &optics,
                    const SceneCamera &cam, cv::Mat &rgb, cv::Mat &surface);

}  // namespace divertrack
