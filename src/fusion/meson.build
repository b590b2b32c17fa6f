# fusion/: gait and colour evidence into diver tracks over time.
divertrack_fusion_sources = files(
  'blob_dynamics.cpp',
  'diver_tracker.cpp',
  'track_filter.cpp',
)
divertrack_sources += divertrack_fusion_sources
divertrack_fusion = static_library('divertrack-fusion', divertrack_fusion_sources,
  include_directories : divertrack_inc,
  dependencies : [],
  override_options : ['optimization=3'],
  pic : true,
)
divertrack_area_libs = [divertrack_fusion] + divertrack_area_libs  # dependents link first
