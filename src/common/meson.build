# common/: the box, the frame type (what a GstDiverMeta says), frame views over planes and
# strides, pixel loops, frame-rate estimation, an exact median of integers, connected
# components by runs.
divertrack_common_sources = files(
  'color_source.cpp',
  'connected_runs.cpp',
  'diver_frame.cpp',
  'frame_rate_estimator.cpp',
  'integer_median.cpp',
  'rect_morphology.cpp',
  'luma_source.cpp',
)
divertrack_areas += [['common', divertrack_common_sources, []]]
