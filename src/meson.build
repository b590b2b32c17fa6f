# libdivertrack: the algorithms, plain C++17, no GStreamer or GLib type in the interface.
divertrack_sources = files(
  'blob_extractor.cpp',
  'cell_grid.cpp',
  'cell_sampler.cpp',
  'color_segmenter.cpp',
  'color_source.cpp',
  'common_mode.cpp',
  'diver_tracker.cpp',
  'dive_scene.cpp',
  'distractors.cpp',
  'diver_model.cpp',
  'fourier_tracker.cpp',
  'frame_rate_estimator.cpp',
  'gait_detector.cpp',
  'gray_world.cpp',
  'hsv_box.cpp',
  'hsv_calibration.cpp',
  'luma_source.cpp',
  'mavlink_encoder.cpp',
  'pixel_output.cpp',
  'scene_config.cpp',
  'scene_geometry.cpp',
  'scene_random.cpp',
  'seafloor.cpp',
  'servo_controller.cpp',
  'sinusoid_fit.cpp',
  'spectral_peak.cpp',
  'spectrum_bank.cpp',
  'track_filter.cpp',
  'track_record.cpp',
  'udp_sender.cpp',
  'water_effects.cpp',
  'water_optics.cpp',
)

divertrack_core = static_library('divertrack',
  divertrack_sources,
  dependencies : [fftw_dep, opencv_dep],
  # The inner loops are written to vectorise; -O3 lets GCC do it in every build type.
  override_options : ['optimization=3'],
  pic : true,
)

divertrack_core_dep = declare_dependency(
  link_with : divertrack_core,
  include_directories : include_directories('.'),
  dependencies : [fftw_dep, opencv_dep],
)
