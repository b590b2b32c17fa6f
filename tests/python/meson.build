# The GstDivertrack-1.0 typelib read from Python (PyGObject).
if python_gi_found
  test('gir', python_gi, args : [files('test_gir.py')], suite : ['python', 'interpreted'], timeout : 120,
    depends : [gstdivertrack_plugin, gstdivertrack_gir],
    env : environment(gir_test_env_vars + {
      'GST_REGISTRY' : meson.current_build_dir() / 'test_gir.registry',
    }))
else
  test('gir', find_program('python3'), args : python_gi_skip, suite : 'python')
endif

# scripts/test-summary.py, which every test script's last line comes from.
test('test-summary', find_program('python3'), args : [files('test_test_summary.py')],
  suite : ['python', 'interpreted'], timeout : 60)
