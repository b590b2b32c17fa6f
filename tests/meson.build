# Everything `meson test` runs. Suites: core (algorithms on raw arrays), elements (gst-check,
# GstHarness), pipeline; benchmarks live in bench/ (meson test --benchmark).

# Under the sanitizers, wrapped system programs (tests/sanitizer/meson.build).
test_plugin_scanner = gst_plugin_scanner
gst_launch_found = find_program('gst-launch-1.0', required : false)
test_gst_launch = gst_launch_found.found() ? gst_launch_found.full_path() : ''
test_path_env = {}
if get_option('b_sanitize') != 'none'
  subdir('sanitizer')
endif

# The environment upstream's tests use (gst-plugins-bad/tests/check/meson.build): no system
# registry scan, our build's plugin first, then the system's; a private registry per test
# (add 'GST_REGISTRY' per test).
gst_test_env_vars = {
  'GST_PLUGIN_SYSTEM_PATH_1_0' : '',
  'GST_PLUGIN_PATH_1_0' : plugin_build_dir + ':' + gst_plugins_system_dir,
  'GST_PLUGIN_SCANNER_1_0' : test_plugin_scanner,
  'CK_DEFAULT_TIMEOUT' : '120',
  'GST_DEBUG' : '*:1',
} + test_path_env

# `meson test --setup valgrind --suite core --suite elements`: upstream's flags
# (gstreamer/tests/check/meson.build), GLib's and our suppressions, gc-friendly GLib.
valgrind = find_program('valgrind', required : false)
if valgrind.found()
  add_test_setup('valgrind',
    exe_wrapper : [valgrind, '--tool=memcheck', '--leak-check=full', '--trace-children=yes',
                   '--errors-for-leak-kinds=definite,indirect', '--error-exitcode=42',
                   '--suppressions=' + meson.current_source_dir() / 'gst.supp',
                   '--suppressions=/usr/share/glib-2.0/valgrind/glib.supp'],
    env : {'G_DEBUG' : 'gc-friendly', 'G_SLICE' : 'always-malloc', 'CK_FORK' : 'no'},
    timeout_multiplier : 20)
endif

gtest_dep = dependency('gtest', main : true, required : false)
test_common_inc = include_directories('common')

subdir('core')
subdir('elements')
subdir('pipeline')
subdir('docs')
subdir('eval')
subdir('realdata')
subdir('fuzz')
subdir('soak')
if get_option('benchmarks').allowed()
  subdir('bench')
endif
