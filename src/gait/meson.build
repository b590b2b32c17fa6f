# gait/: the paper's Fourier tracker (cells, spectra, the kick band, localisation), and the
# crossing-swimmer stage in crossing/.
subdir('crossing')
divertrack_gait_sources = files(
  'cell_grid.cpp',
  'cell_sampler.cpp',
  'common_mode.cpp',
  'fourier_tracker.cpp',
  'gait_detector.cpp',
  'kick_localizer.cpp',
  'sinusoid_fit.cpp',
  'spectral_peak.cpp',
  'spectrum_bank.cpp',
)
divertrack_gait_sources += divertrack_crossing_sources
divertrack_sources += divertrack_gait_sources
divertrack_gait = static_library('divertrack-gait', divertrack_gait_sources,
  include_directories : divertrack_inc,
  dependencies : [fftw_dep, opencv_dep],
  override_options : ['optimization=3'],
  pic : true,
)
divertrack_area_libs = [divertrack_gait] + divertrack_area_libs  # dependents link first
