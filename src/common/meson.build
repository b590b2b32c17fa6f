# common/: the box, the frame type (what a GstDiverMeta says), frame views over planes and
# strides, pixel loops, frame-rate estimation.
divertrack_common_sources = files(
  'color_source.cpp',
  'diver_frame.cpp',
  'frame_rate_estimator.cpp',
  'integer_median.cpp',
  'luma_source.cpp',
)
divertrack_areas += [['common', divertrack_common_sources, []]]
