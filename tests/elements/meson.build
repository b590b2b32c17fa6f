# gst-check element tests (GstHarness), each with a private registry.
element_tests = [
  'meta',
  'fouriergait',
  'colorblob',
  'divertestsrc',
  'diverfuse',
  'states',
]

foreach t : element_tests
  exe = executable('test_' + t, 'test_' + t + '.cpp',
    dependencies : [gst_check_dep, gst_video_dep, gstdivertrack_dep],
    include_directories : test_common_inc)
  env = environment(gst_test_env_vars + {
    'GST_REGISTRY' : meson.current_build_dir() / 'test_' + t + '.registry',
  })
  test(t, exe, suite : 'elements', env : env, timeout : 300, depends : gstdivertrack_plugin)
endforeach
