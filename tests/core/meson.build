# Algorithm tests on raw arrays: no GStreamer.
core_tests = [
  'cell_grid',
  'cell_sampler',
  'spectral_peak',
  'sinusoid_fit',
  'gait_detector',
  'kick_localizer',
  'crossing_detector',
  'frame_rate_estimator',
  'diver_tracker',
  'hsv_box',
  'hsv_calibration',
  'color_segmenter',
  'blob_extractor',
  'dive_scene',
  'servo_controller',
  'track_record',
  'mavlink_encoder',
  'udp_sender',
]

if gtest_dep.found()
  foreach t : core_tests
    exe = executable('test_' + t, 'test_' + t + '.cpp',
      dependencies : [divertrack_core_dep, gtest_dep],
      include_directories : test_common_inc)
    test(t, exe, suite : 'core', protocol : 'gtest', timeout : 120)
  endforeach
endif
