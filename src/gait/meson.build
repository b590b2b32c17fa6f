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
divertrack_areas += [['gait', divertrack_gait_sources, [fftw_dep, opencv_dep]]]
