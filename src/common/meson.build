# common/: the box, the frame type (what a GstDiverMeta says), frame views over planes and
# strides, pixel loops, frame-rate estimation.
divertrack_common_sources = files(
  'color_source.cpp',
  'diver_frame.cpp',
  'frame_rate_estimator.cpp',
  'luma_source.cpp',
)
divertrack_sources += divertrack_common_sources
divertrack_common = static_library('divertrack-common', divertrack_common_sources,
  include_directories : divertrack_inc,
  dependencies : [],
  override_options : ['optimization=3'],
  pic : true,
)
divertrack_area_libs = [divertrack_common] + divertrack_area_libs  # dependents link first
