# colour/: fin-colour segmentation (HSV box, grey world, calibration against the fins'
# surroundings, the scene's water colours) and blobs.
divertrack_colour_sources = files(
  'blob_extractor.cpp',
  'color_segmenter.cpp',
  'fin_colour_model.cpp',
  'gray_world.cpp',
  'hsv_box.cpp',
  'hsv_calibration.cpp',
  'veil_estimate.cpp',
  'water_learning.cpp',
  'water_model.cpp',
)
divertrack_areas += [['colour', divertrack_colour_sources, [opencv_dep]]]
