# Soak (suite 'soak'): the whole chain over 100,000 frames of 96x72; resident memory and the
# per-frame CPU time must level off after warm-up (soak_chain.cpp says how it is measured).
# It runs alone: on 2 cores a test running beside it moved its per-tenth CPU times by up to
# 50% (a 1.54 drift ratio in one run, 1.03 alone on the same build).
soak_chain = executable('soak_chain', 'soak_chain.cpp',
  dependencies : [gst_dep],
  include_directories : test_common_inc)
test('chain', soak_chain,
  args : ['--frames', '100000', '--width', '96', '--height', '72',
          '--out', meson.current_build_dir() / 'soak.jsonl'],
  suite : 'soak', timeout : 900, is_parallel : false, depends : gstdivertrack_plugin,
  env : environment(gst_test_env_vars + {
    'GST_REGISTRY' : meson.current_build_dir() / 'soak.registry'}))
