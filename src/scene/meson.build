# scene/: the synthetic dive that divertestsrc renders, with its ground truth.
divertrack_scene_sources = files(
  'command_link.cpp',
  'distractors.cpp',
  'dive_scene.cpp',
  'diver_model.cpp',
  'diver_route.cpp',
  'pixel_output.cpp',
  'scene_config.cpp',
  'scene_geometry.cpp',
  'scene_random.cpp',
  'seafloor.cpp',
  'surface_waves.cpp',
  'vehicle_model.cpp',
  'water_effects.cpp',
  'water_optics.cpp',
)
# thread_dep: command_link's lock and condition variable.
divertrack_areas += [['scene', divertrack_scene_sources, [opencv_dep, thread_dep]]]
