# The element pages in docs/elements/ name every property, signal and pad template.
docs_exe = executable('test_docs', 'test_docs.cpp', dependencies : [gst_check_dep])
test('docs', docs_exe, args : [meson.project_source_root() / 'docs' / 'elements'],
  suite : 'elements',
  env : environment(gst_test_env_vars + {
    'GST_REGISTRY' : meson.current_build_dir() / 'test_docs.registry',
  }),
  depends : gstdivertrack_plugin)
