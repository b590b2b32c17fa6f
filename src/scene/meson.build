# scene/: the synthetic dive that divertestsrc renders, with its ground truth.
divertrack_scene_sources = files(
  'distractors.cpp',
  'dive_scene.cpp',
  'diver_model.cpp',
  'pixel_output.cpp',
  'scene_config.cpp',
  'scene_geometry.cpp',
  'scene_random.cpp',
  'seafloor.cpp',
  'water_effects.cpp',
  'water_optics.cpp',
)
divertrack_sources += divertrack_scene_sources
divertrack_scene = static_library('divertrack-scene', divertrack_scene_sources,
  include_directories : divertrack_inc,
  dependencies : [opencv_dep],
  override_options : ['optimization=3'],
  pic : true,
)
divertrack_area_libs = [divertrack_scene] + divertrack_area_libs  # dependents link first
