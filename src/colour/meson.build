# colour/: fin-colour segmentation (HSV box, grey world, calibration) and blobs.
divertrack_colour_sources = files(
  'blob_extractor.cpp',
  'color_segmenter.cpp',
  'gray_world.cpp',
  'hsv_box.cpp',
  'hsv_calibration.cpp',
)
divertrack_sources += divertrack_colour_sources
divertrack_colour = static_library('divertrack-colour', divertrack_colour_sources,
  include_directories : divertrack_inc,
  dependencies : [opencv_dep],
  override_options : ['optimization=3'],
  pic : true,
)
divertrack_area_libs = [divertrack_colour] + divertrack_area_libs  # dependents link first
