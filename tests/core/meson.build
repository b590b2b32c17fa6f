# Algorithm tests on raw arrays, no GStreamer: one folder per area of src/, the same names.
core_tests = {
  'common' : ['connected_runs', 'frame_rate_estimator', 'integer_median', 'rect_morphology'],
  'gait' : ['cell_grid', 'cell_sampler', 'fourier_tracker', 'gait_detector', 'kick_localizer', 'sinusoid_fit', 'spectral_peak'],
  'gait/crossing' : ['crossing_detector', 'silhouette_extractor'],
  'colour' : ['blob_extractor', 'color_segmenter', 'fin_colour_model', 'hsv_box', 'hsv_calibration', 'veiling_light', 'water_model'],
  'fusion' : ['cue_agreement', 'diver_track_set', 'diver_tracker'],
  'control' : ['command_datagram', 'failsafe', 'line_output', 'mavlink_encoder', 'reopen_backoff', 'servo_controller',
    'track_record', 'udp_opener', 'udp_receiver', 'udp_sender'],
  'scene' : ['camera_pose', 'command_link', 'dive_scene', 'diver_route', 'vehicle_model'],
}

if gtest_dep.found()
  foreach area, tests : core_tests
    foreach t : tests
      exe = executable('test_' + t, area / 'test_' + t + '.cpp',
        dependencies : [divertrack_core_dep, gtest_dep],
        include_directories : test_common_inc)
      test(t, exe, suite : 'core', protocol : 'gtest', timeout : 120)
    endforeach
  endforeach
endif
