# overlay/: drawing tracks, candidates, blobs and insets onto planes.
divertrack_overlay_sources = files(
  'overlay_canvas.cpp',
  'overlay_painter.cpp',
)
divertrack_sources += divertrack_overlay_sources
divertrack_overlay = static_library('divertrack-overlay', divertrack_overlay_sources,
  include_directories : divertrack_inc,
  dependencies : [opencv_dep],
  override_options : ['optimization=3'],
  pic : true,
)
divertrack_area_libs = [divertrack_overlay] + divertrack_area_libs  # dependents link first
