# The accuracy evaluation (issue 5; the paper's Sec. IV, Tables I and II): `meson test --suite
# eval`. One test per scenario and seed, run in parallel, each scoring gait-only, color-only and
# fused in one pipeline pass and writing eval/<scenario>-seed<K>.json. Every test asserts the
# targets (fused error <= 2.2% with a diver, gait-only <= 20% on open-water, pool and lateral,
# false outputs <= 2% on empty), on both seeds: seed 2, the check against tuning to seed 1, is
# held to the same bounds, not looser ones, because the targets are the paper's claim for any
# dive of the scenario, and seed 2 meets them (docs/accuracy.md); a margin would let a
# regression that only shows on an unseen layout pass. The last test (priority -100, alone)
# combines them into eval/report.md, report.json and accuracy.png; scripts/eval.sh copies those
# into docs/.
eval_scenarios = ['open-water', 'pool', 'reef', 'surge', 'glide', 'lateral', 'exit', 'empty',
  'caustic-pool', 'near-hue', 'reef-empty']
eval_seed = '1'
eval_check_seed = '2'
eval_frames = '1800' # 60 s at 30000/1001
eval_out = meson.current_build_dir() / 'results'
# Targets the trackers do not meet yet: test name ('reef', or 'reef-seed2' for the check seed)
# : [modes]. A miss listed here is measured and reported but does not fail the suite; meeting
# the target does, so an entry must go as soon as the shortfall is fixed. The side-on diver
# (`lateral`) has been off it since fused found it too (docs/lateral.md). Measured at the
# scenarios' introduction (issue 16): caustic-pool, fused 100% error on 8 outputs (seed 1) and
# no output (seed 2), the gait candidates on the caustics (gait-only 61% / 72% error) and
# blue finding no navy fin; reef-empty, fused false outputs 26.5% / 21.7%, 1.5% / 3.1% once
# fusion measured how often its cues agree (src/fusion/cue_agreement.h), and 0% / 0% since a
# blob that passes through a kick cell within one period of its kick gets no support from it
# (src/fusion/diver_tracker.cpp, PassesThrough): both seeds meet the target.
# random-p90: fused gives no output at all on 19 of the 30 random dives with a diver (p90
# undefined, ranked worst): colorblob finds no white fins on any of them, no yellow or blue
# ones at 17-30 m or in murk, no orange or black ones at 17-26 m or 6-8 m away, and fused mode
# takes no kick alone (docs/accuracy.md, "Randomised dives"; docs/accuracy-notes.md, "A kick
# alone starts a fused track where colour is blind").
eval_known_misses = {
  'caustic-pool' : ['fused'],
  'caustic-pool-seed2' : ['fused'],
  'random-p90' : ['fused'],
}
# Randomised dives (issue 16): eval_random_dives configurations drawn by random_dives.cpp from
# this master seed, fixed with the generator before any of them was run. One test per dive
# (random-NN, writing results/random-NN.json, asserting only that the harness scored every
# frame), then random-p90 asserts the 90th percentile of the fused error with coasting over
# all of them; its known miss is eval_known_misses['random-p90'] = ['fused'].
eval_random_seed = '20261217'
eval_random_dives = 36
eval_random_args = ['--random-seed', eval_random_seed, '--random-dives',
  eval_random_dives.to_string()]

diver_eval = executable('diver_eval', 'diver_eval.cpp', 'random_dives.cpp',
  dependencies : [gst_dep, gst_video_dep, gstdivertrack_dep, opencv_dep],
  include_directories : test_common_inc)

# A research probe for the side-on diver (docs/lateral.md): built, not run by the suite.
kick_probe = executable('kick_probe', 'kick_probe.cpp', dependencies : [divertrack_core_dep])

# A research probe for the randomised dives (docs/accuracy-notes.md, "What still fails"): the
# diver's contrast against the sensor noise, and how often the kick cells hold the diver.
# Built, not run by the suite.
diver_contrast = executable('diver_contrast', 'diver_contrast.cpp', 'random_dives.cpp',
  dependencies : [gst_dep, gst_video_dep, gstdivertrack_dep],
  include_directories : test_common_inc)

eval_env = gst_test_env_vars + {
  'GST_DEBUG' : '*:1,divertestsrc:2,fouriergait:2,colorblob:2,diverfuse:2'}

foreach s : eval_scenarios
  foreach seed : [eval_seed, eval_check_seed]
    args = ['--scenario', s, '--seed', seed, '--frames', eval_frames, '--out', eval_out]
    name = seed == eval_seed ? s : s + '-seed' + seed
    foreach m : eval_known_misses.get(name, [])
      args += ['--known-miss', m]
    endforeach
    test(name, diver_eval, args : args, suite : 'eval', timeout : 900, is_parallel : true,
      depends : gstdivertrack_plugin,
      env : environment(eval_env + {
        'GST_REGISTRY' : meson.current_build_dir() / 'eval-' + name + '.registry'}))
  endforeach
endforeach

foreach i : range(eval_random_dives)
  name = 'random-' + (i < 10 ? '0' : '') + i.to_string()
  test(name, diver_eval, args : ['--random-dive', i.to_string(), '--out', eval_out] + eval_random_args,
    suite : 'eval', timeout : 900, is_parallel : true, depends : gstdivertrack_plugin,
    env : environment(eval_env + {
      'GST_REGISTRY' : meson.current_build_dir() / 'eval-' + name + '.registry'}))
endforeach

# The draws are those committed with the master seed (random_dives.txt, listed before any dive
# was run): a change to the generator shows as a change to that file.
test('random-draws', diver_eval,
  args : ['--random-list', '--random-expect', files('random_dives.txt')] + eval_random_args,
  suite : 'eval', timeout : 30,
  env : environment(eval_env + {
    'GST_REGISTRY' : meson.current_build_dir() / 'eval-random-draws.registry'}))

random_p90_args = ['--random-summary', eval_out] + eval_random_args
foreach m : eval_known_misses.get('random-p90', [])
  random_p90_args += ['--known-miss', m]
endforeach
test('random-p90', diver_eval, args : random_p90_args,
  suite : 'eval', priority : -90, is_parallel : false, timeout : 60,
  env : environment(eval_env + {
    'GST_REGISTRY' : meson.current_build_dir() / 'eval-random-p90.registry'}))

# The tee'd branches behave as three separate pipelines (each diverfuse owns its meta copy).
test('tee-check', diver_eval,
  args : ['--tee-check', '--scenario', 'reef', '--seed', eval_seed, '--frames', '450'],
  suite : 'eval', timeout : 600, depends : gstdivertrack_plugin,
  env : environment(eval_env + {
    'GST_REGISTRY' : meson.current_build_dir() / 'eval-tee-check.registry'}))

test('report', diver_eval,
  args : ['--report', eval_out, '--seed', eval_seed, '--check-seed', eval_check_seed]
    + eval_random_args,
  suite : 'eval', priority : -100, is_parallel : false, timeout : 60,
  env : environment(eval_env + {
    'GST_REGISTRY' : meson.current_build_dir() / 'eval-report.registry'}))

# The closed loop (issue 17): the vehicle following the diver's route, scored with the fused
# tracker, with the truth as tracker and with no control (closed_loop.cpp, loop_score.h).
closed_loop = executable('closed_loop', 'closed_loop.cpp', 'loop_score.cpp',
  dependencies : [gst_dep, gst_video_dep, gstdivertrack_dep, opencv_dep, divertrack_core_dep],
  include_directories : test_common_inc)

# The issue's targets, asserted on the fused run of a 5-minute dive with a buddy pair on an
# open-water and a reef scene (seed 1), and on the truth-as-tracker run beside it (always: what
# the controller and the vehicle can do), the no-control run reported: in view >= 95%
# (within 3 times the set distance), median centring <= 0.15, no identity switch, every loss
# re-acquired within 5 s of the diver's return, no command acted on without a track. Known
# misses, fused only (docs/closed-loop.md): both. The fused track is lost again and again
# (colour finds the fins only within ~3.5 m, and not on a diver turned 60 degrees away; the
# lookalike buddy makes the evidence ambiguous), and the diver swims out of reach: in view
# 20.6% (open water) and 9.1% (reef) of the 5 minutes, against 100% with the truth as the
# tracker and 6.2% with no control.
closed_loop_known_misses = ['open-water', 'reef']
foreach s : ['open-water', 'reef']
  args = ['--scenario', s, '--seed', '1', '--seconds', '300', '--buddy', '--out', eval_out,
    '--check']
  if closed_loop_known_misses.contains(s)
    args += ['--known-miss']
  endif
  test('closed-loop-' + s, closed_loop, args : args, suite : 'eval', timeout : 1800,
    is_parallel : true, depends : gstdivertrack_plugin,
    env : environment(eval_env + {
      'GST_REGISTRY' : meson.current_build_dir() / 'closed-loop-' + s + '.registry'}))
endforeach

# The loop's score on frames built by hand (suite 'core': no pipeline).
if gtest_dep.found()
  test('loop_score', executable('test_loop_score', 'test_loop_score.cpp', 'loop_score.cpp',
      dependencies : [gtest_dep]),
    suite : 'core', protocol : 'gtest', timeout : 60)
endif
