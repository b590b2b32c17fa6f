# colour/: fin-colour segmentation (HSV box, grey world, calibration) and blobs.
divertrack_colour_sources = files(
  'blob_extractor.cpp',
  'color_segmenter.cpp',
  'gray_world.cpp',
  'hsv_box.cpp',
  'hsv_calibration.cpp',
)
divertrack_areas += [['colour', divertrack_colour_sources, [opencv_dep]]]
