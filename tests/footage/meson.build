# The footage suite (issue 16): clips from another renderer, with truth, scored as their
# README says (tests/footage/footage_eval.py). One test per clip, then `footage-report`.
# Where the clips are absent each test skips and says so. Kept out of the sanitizer and
# valgrind runs (scripts/test-sanitize.sh leaves the suite out), like eval.
footage_dir = get_option('footage_dir')
if footage_dir == ''
  footage_dir = meson.project_source_root() / '..' / 'shared' / 'footage'
endif
footage_clips = ['reef_yellow', 'surge_flicker', 'kelp_black', 'lateral', 'empty_reef']
# Targets missed today, clip : [target names]: measured and reported, not failing; meeting the
# target fails the test, so an entry must go as soon as the shortfall is fixed.
footage_known_misses = {}
footage_out = meson.current_build_dir() / 'results'
footage_eval = files('footage_eval.py')

if test_gst_launch != ''
  footage_env = gst_test_env_vars + {
    'GST_DEBUG' : '*:1',
    'DIVERTRACK_FOOTAGE' : footage_dir,
  }
  foreach clip : footage_clips
    args = [footage_eval, '--clip', clip, '--out', footage_out, '--gst-launch', test_gst_launch]
    foreach t : footage_known_misses.get(clip, [])
      args += ['--known-miss', t]
    endforeach
    test('footage-' + clip, python3_prog, args : args, suite : 'footage', timeout : 600,
      depends : gstdivertrack_plugin,
      env : environment(footage_env + {
        'GST_REGISTRY' : meson.current_build_dir() / 'footage-' + clip + '.registry'}))
  endforeach
  test('footage-report', python3_prog, args : [footage_eval, '--report', footage_out],
    suite : 'footage', priority : -100, is_parallel : false, timeout : 60)
endif
