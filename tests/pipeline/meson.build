# Whole pipelines, as gst-launch lines users write; outputs land in this build folder
# (overlay.png is the figure docs/elements/diveroverlay.md shows).
pipeline_exe = executable('test_pipelines', 'test_pipelines.cpp',
  dependencies : [gst_check_dep])
test('pipelines', pipeline_exe, args : [meson.current_build_dir()], suite : 'pipeline',
  env : environment(gst_test_env_vars + {
    'GST_REGISTRY' : meson.current_build_dir() / 'test_pipelines.registry',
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
