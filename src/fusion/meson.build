# fusion/: gait and colour evidence into diver tracks over time.
divertrack_fusion_sources = files(
  'blob_dynamics.cpp',
  'cue_agreement.cpp',
  'diver_track_set.cpp',
  'diver_tracker.cpp',
  'track_filter.cpp',
)
divertrack_areas += [['fusion', divertrack_fusion_sources, []]]
