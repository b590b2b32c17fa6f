# Whole pipelines, as gst-launch lines users write; outputs land in this build folder
# (overlay.png is the figure docs/elements/diveroverlay.md shows).
pipeline_exe = executable('test_pipelines', 'test_pipelines.cpp',
  dependencies : [gst_check_dep])
test('pipelines', pipeline_exe, args : [meson.current_build_dir()], suite : 'pipeline',
  env : environment(gst_test_env_vars + {
    'GST_REGISTRY' : meson.current_build_dir() / 'test_pipelines.registry',
  }),
  timeout : 600, depends : gstdivertrack_plugin)

# The closed loop: divertestsrc as a vehicle driven by divercontrolsink (issue 17).
closed_loop_exe = executable('test_closed_loop', 'test_closed_loop.cpp',
  dependencies : [gst_check_dep, gstdivertrack_dep], include_directories : test_common_inc)
test('closed-loop', closed_loop_exe, suite : 'pipeline',
  env : environment(gst_test_env_vars + {
    'GST_REGISTRY' : meson.current_build_dir() / 'test_closed_loop.registry',
  }),
  timeout : 600, depends : gstdivertrack_plugin)

# The examples that need no camera or network, run as users would run them.
test('examples', find_program('bash'),
  args : [files('run_examples.sh'), meson.project_source_root() / 'examples',
          meson.current_build_dir()],
  suite : 'pipeline',
  env : environment(gst_test_env_vars + {
    'GST_REGISTRY' : meson.current_build_dir() / 'test_examples.registry',
  }),
  timeout : 300, depends : gstdivertrack_plugin)

# Awkward frame sizes and formats through the whole chain.
test('sizes', find_program('bash'),
  args : [files('run_sizes.sh'), meson.current_build_dir()],
  suite : 'pipeline',
  env : environment(gst_test_env_vars + {
    'GST_REGISTRY' : meson.current_build_dir() / 'test_sizes.registry',
  }),
  timeout : 600, depends : gstdivertrack_plugin)

# The C program (examples/c) and the Python one (examples/python, through the typelib) on the
# same scene: sane track lines, and the same lines from both.
check_track_lines = files('check_track_lines.py')
example_source_dir = meson.project_source_root() / 'examples'
example_scene = ['--frames', '150', '--width', '640', '--height', '360']
if get_option('examples').allowed()
  test('c-example', python3_prog,
    args : [check_track_lines] + example_scene + ['--', diver_track_c.full_path()],
    suite : ['pipeline', 'interpreted'], timeout : 300, depends : [gstdivertrack_plugin, diver_track_c],
    env : environment(gir_test_env_vars + {
      'GST_REGISTRY' : meson.current_build_dir() / 'test_c_example.registry'}))
endif

if python_gi_found and get_option('examples').allowed()
  test('python-example', python3_prog,
    args : [check_track_lines] + example_scene +
           ['--same-as', diver_track_c.full_path(), '--',
            python_gi.full_path(), example_source_dir / 'python' / 'diver_track.py'],
    suite : ['pipeline', 'python', 'interpreted'], timeout : 300,
    depends : [gstdivertrack_plugin, diver_track_c, gstdivertrack_gir],
    env : environment(gir_test_env_vars + {
      'GST_REGISTRY' : meson.current_build_dir() / 'test_python_example.registry'}))
else
  test('python-example', python3_prog, args : python_gi_skip, suite : ['pipeline', 'python'])
endif

# Bad input through whole pipelines (caps, property values, timestamps, rate 0/1,
# renegotiation, a flushing seek, truncated and corrupt files, properties changed from another
# thread while PLAYING).
bad_input_exe = executable('test_bad_input', 'test_bad_input.cpp',
  dependencies : [gst_check_dep, gst_video_dep, gstdivertrack_dep])
test('bad-input', bad_input_exe, suite : 'pipeline',
  env : environment(gst_test_env_vars + {
    'GST_REGISTRY' : meson.current_build_dir() / 'test_bad_input.registry',
    'DIVERTRACK_CHECK_JSONL' : meson.project_source_root() / 'tests' / 'elements' / 'check_jsonl.py',
    'PYTHON3' : python3_prog.full_path(),
  }),
  timeout : 600, depends : gstdivertrack_plugin)
