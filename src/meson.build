# libdivertrack: the algorithms, plain C++17, no GStreamer or GLib type in the interface.
# One static library per area, in the order the data flows; an area includes only common/
# and the areas before it (tests/docs checks that), by area path: "gait/fourier_tracker.h".
divertrack_inc = include_directories('.')
divertrack_sources = []  # every area's sources: tests/fuzz builds them once more, instrumented
divertrack_area_libs = []

subdir('common')
subdir('gait')
subdir('colour')
subdir('fusion')
subdir('control')
subdir('overlay')
subdir('scene')

divertrack_core_dep = declare_dependency(
  link_with : divertrack_area_libs,
  include_directories : divertrack_inc,
  dependencies : [fftw_dep, opencv_dep, thread_dep],
)
