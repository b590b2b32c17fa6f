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

# ThreadSanitizer builds (meson setup build-tsan -Db_sanitize=thread -Db_lundef=false): GLib's
# futex-based GMutex/GCond are invisible to TSan, so every test preloads pthread versions
# (tsan/glib_locks.c); the registry is scanned in-process, as the uninstrumented
# gst-plugin-scanner cannot load an instrumented plugin.
if get_option('b_sanitize').contains('thread')
  glib_locks = shared_library('glib_locks', 'tsan/glib_locks.c',
    dependencies : dependency('glib-2.0'))
  gst_test_env_vars += {
    'LD_PRELOAD' : glib_locks.full_path(),
    'GST_REGISTRY_FORK' : 'no',
    'TSAN_OPTIONS' : 'halt_on_error=1 second_deadlock_stack=1 suppressions=' +
                     meson.current_source_dir() / 'tsan' / 'tsan.supp',
  }
endif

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

# Python tests of the typelib. python3-gi is built for Debian's interpreter; a python3 earlier
# on PATH (pyenv, a venv) may lack it.
pymod = import('python')
python_gi = pymod.find_installation('python3', modules : ['gi'], required : false)
if not python_gi.found()
  python_gi = pymod.find_installation('/usr/bin/python3', modules : ['gi'], required : false)
endif
python_gi_found = python_gi.found() and gir_dep.found()
# The typelib and the library it names, from the build tree.
gir_test_env_vars = gst_test_env_vars + {
  'GI_TYPELIB_PATH' : gir_build_dir,
  'LD_LIBRARY_PATH' : gir_build_dir,
}
python_gi_skip = ['-c', 'print("needs python3-gi and the GstDivertrack typelib ' +
                  '(-Dintrospection): run scripts/install-deps.sh"); raise SystemExit(77)']
test_common_inc = include_directories('common')

subdir('core')
subdir('layout')
subdir('elements')
subdir('pipeline')
subdir('python')
subdir('install')
subdir('docs')
subdir('eval')
subdir('footage')
subdir('realdata')
subdir('fuzz')
subdir('soak')
subdir('batch')
if get_option('benchmarks').allowed()
  subdir('bench')
endif
