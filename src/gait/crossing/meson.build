# gait/crossing/: the crossing-swimmer stage (silhouettes against the water, their tracks,
# the outline's beat). Part of the gait library: it reports gait candidates on the cell grid.
divertrack_crossing_sources = files(
  'crossing_detector.cpp',
  'silhouette_extractor.cpp',
  'silhouette_tracks.cpp',
)
