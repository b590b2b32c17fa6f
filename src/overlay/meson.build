# overlay/: drawing tracks, candidates, blobs and insets onto planes.
divertrack_overlay_sources = files(
  'overlay_canvas.cpp',
  'overlay_painter.cpp',
)
divertrack_areas += [['overlay', divertrack_overlay_sources, [opencv_dep]]]
