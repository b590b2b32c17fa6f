# Real footage (issue 5, part 4; docs/realdata.md): `meson test --suite realdata`.
# vtest_gait fetches OpenCV's vtest.avi (scripts/fetch-vtest.sh: `apt-get download opencv-doc`,
# one file extracted into data/ of this build directory, never into the source tree), runs
# fouriergait over it with cells sized for its ~25x70 px walkers and scores the candidates
# against an OpenCV-only reference (MOG2 background subtraction, cross-checked by HOG on every
# 20th frame), for the chosen setting and a sensitivity sweep (~40 s on 2 cores). It skips (77)
# when the video cannot be had. Results: results/vtest.{json,md,png}, results/vtest-misses.png.
vtest_gait = executable('vtest_gait', 'vtest_gait.cpp',
  dependencies : [gst_dep, gst_video_dep, gstdivertrack_dep, opencv_dep],
  include_directories : test_common_inc)

test('vtest-gait', vtest_gait,
  args : ['--sweep', '--hog', '--fetch', meson.project_source_root() / 'scripts' / 'fetch-vtest.sh',
    '--data-dir', meson.current_build_dir() / 'data',
    '--out', meson.current_build_dir() / 'results'],
  suite : 'realdata', timeout : 600, depends : gstdivertrack_plugin,
  env : environment(gst_test_env_vars + {
    'GST_DEBUG' : '*:1,fouriergait:2',
    'GST_REGISTRY' : meson.current_build_dir() / 'vtest-gait.registry'}))
