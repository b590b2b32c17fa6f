# gst-check element tests (GstHarness), each with a private registry.
element_tests = [
  'meta',
  'fouriergait',
  'colorblob',
  'divertestsrc',
  'diverfuse',
  'diveroverlay',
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

# The plugin's glue library (the meta converter), on its own.
test_diverframe = executable('test_diverframe', 'test_diverframe.cpp',
  dependencies : [gst_check_dep, divertrack_glue_dep])
test('diverframe', test_diverframe, suite : 'elements', env : environment(gst_test_env_vars + {
  'GST_REGISTRY' : meson.current_build_dir() / 'test_diverframe.registry',
}), timeout : 60)

# divercontrolsink: the element test parses its JSON lines back with Python's json module; a
# gst-launch pipeline test checks the same file format; the MAVLink bytes are decoded by an
# independent implementation (node-mavlink, installed into tests/node by install-deps.sh).
# Those driven by Python or Node are also in suite 'interpreted', which scripts/test-valgrind.sh
# leaves out: valgrind would check the interpreter and gst-launch-1.0, not our code.
python3_prog = find_program('python3')
check_jsonl = files('check_jsonl.py')
control_env_vars = gst_test_env_vars + {
  'DIVERTRACK_CHECK_JSONL' : meson.current_source_dir() / 'check_jsonl.py',
  'PYTHON3' : python3_prog.full_path(),
}
control_env = environment(control_env_vars + {
  'GST_REGISTRY' : meson.current_build_dir() / 'test_divercontrolsink.registry',
})
test_divercontrolsink = executable('test_divercontrolsink', 'test_divercontrolsink.cpp',
  dependencies : [gst_check_dep, gst_video_dep, gstdivertrack_dep],
  include_directories : test_common_inc)
test('divercontrolsink', test_divercontrolsink, suite : 'elements', env : control_env,
  timeout : 300, depends : gstdivertrack_plugin)

if test_gst_launch != ''
  test('divercontrolsink-jsonl-pipeline', python3_prog,
    args : [check_jsonl, '--launch', test_gst_launch,
            meson.current_build_dir() / 'divercontrolsink-pipeline.jsonl'],
    suite : ['elements', 'interpreted'], timeout : 120, depends : gstdivertrack_plugin,
    env : environment(control_env_vars + {
      'GST_REGISTRY' : meson.current_build_dir() / 'divercontrolsink-jsonl.registry'}))
endif

mavlink_capture = executable('mavlink_capture', 'mavlink_capture.cpp',
  dependencies : [gst_check_dep, gst_video_dep, gstdivertrack_dep])
node_prog = find_program('node', 'nodejs', required : false)
if node_prog.found()
  test('divercontrolsink-mavlink-node', node_prog,
    args : [files('../node/check_mavlink.cjs'), mavlink_capture.full_path()],
    suite : ['elements', 'interpreted'], timeout : 120, depends : [gstdivertrack_plugin, mavlink_capture],
    env : environment(control_env_vars + {
      'GST_REGISTRY' : meson.current_build_dir() / 'divercontrolsink-mavlink.registry'}))
else
  test('divercontrolsink-mavlink-node', python3_prog,
    args : ['-c', 'print("node not found: run scripts/install-deps.sh"); raise SystemExit(77)'],
    suite : ['elements', 'interpreted'])
endif
