# libdivertrack: the algorithms, plain C++17, no GStreamer or GLib type in the interface.
# One static library per area, in the order the data flows; an area includes only common/
# and the areas before it (tests/layout checks that), by area path: "gait/fourier_tracker.h".
divertrack_inc = include_directories('.')
divertrack_areas = []  # [name, sources, dependencies], each subdir adding its own

subdir('common')
subdir('gait')
subdir('colour')
subdir('fusion')
subdir('control')
subdir('overlay')
subdir('scene')

divertrack_sources = []  # every area's sources: tests/fuzz builds them once more, instrumented
divertrack_area_libs = []
foreach area : divertrack_areas
  divertrack_sources += area[1]
  # Dependents link first: the libraries go on the line in reverse order of the data flow.
  divertrack_area_libs = [static_library('divertrack-' + area[0], area[1],
    include_directories : divertrack_inc,
    dependencies : area[2],
    # The inner loops are written to vectorise; -O3 lets GCC do it in every build type.
    override_options : ['optimization=3'],
    pic : true,
  )] + divertrack_area_libs
endforeach

divertrack_core_dep = declare_dependency(
  link_with : divertrack_area_libs,
  include_directories : divertrack_inc,
  dependencies : [fftw_dep, opencv_dep, thread_dep],
)
