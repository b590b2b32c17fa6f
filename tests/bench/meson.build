# Benchmarks: `meson test --benchmark` (or --benchmark --suite NAME). Speed is measured here,
# never by timed unit tests.
benchmark_dep = dependency('benchmark', required : false)
gst_app_dep = dependency('gstreamer-app-1.0', version : gst_req)

if benchmark_dep.found()
  bench_fouriergait = executable('bench_fouriergait', 'bench_fouriergait.cpp',
    dependencies : [divertrack_core_dep, benchmark_dep])
  benchmark('fouriergait-core', bench_fouriergait, suite : 'fouriergait', timeout : 600,
    args : ['--benchmark_min_time=1'])
endif

# divertestsrc's renderer, fixed camera and vehicle=true (ms per frame, 320x240 and 720x480).
if benchmark_dep.found()
  bench_dive_scene = executable('bench_dive_scene', 'bench_dive_scene.cpp',
    dependencies : [divertrack_core_dep, benchmark_dep])
  benchmark('dive-scene', bench_dive_scene, suite : 'divertestsrc', timeout : 600,
    args : ['--benchmark_min_time=1'])
endif

bench_element_pipeline = executable('bench_element_pipeline', 'bench_element_pipeline.cpp',
  dependencies : [gst_dep, gst_video_dep, gst_app_dep])
bench_env = environment(gst_test_env_vars + {
  'GST_REGISTRY' : meson.current_build_dir() / 'bench.registry',
})
# Each analyser in a pipeline against the same pipeline without it, on the format it is
# usually fed (I420 from decoders; GRAY8 shows fouriergait's luma path alone).
pipeline_benchmarks = [
  ['fouriergait', 'GRAY8'],
  ['fouriergait', 'I420'],
  ['colorblob', 'I420'],
  ['fouriergait ! colorblob ! diverfuse', 'I420'],
]
foreach b : pipeline_benchmarks
  foreach size : [['720', '480'], ['1920', '1080']]
    name = b[0].replace(' ! ', '+') + '-' + b[1] + '-' + size[0] + 'x' + size[1]
    benchmark('pipeline-' + name, bench_element_pipeline,
      suite : b[0] == 'fouriergait' ? 'fouriergait' : 'pipeline', env : bench_env,
      timeout : 600, depends : gstdivertrack_plugin, args : [b[0], b[1], size[0], size[1]])
  endforeach
endforeach

# colorblob: the core per frame (ns per frame, 720x480 and 1080p, I420 and BGRx).
if benchmark_dep.found()
  bench_colorblob = executable('bench_colorblob', 'bench_colorblob.cpp',
    dependencies : [divertrack_core_dep, benchmark_dep],
    include_directories : test_common_inc)
  benchmark('colorblob', bench_colorblob, suite : 'colorblob', timeout : 600,
    args : ['--benchmark_min_time=1'])
endif

# divercontrolsink: push-to-return per buffer (meta in, PID, JSON line, UDP, message).
bench_divercontrolsink = executable('bench_divercontrolsink', 'bench_divercontrolsink.cpp',
  dependencies : [gst_check_dep, gstdivertrack_dep])
benchmark('divercontrolsink', bench_divercontrolsink, suite : 'divercontrolsink',
  timeout : 600, depends : gstdivertrack_plugin,
  env : environment(gst_test_env_vars + {
    'GST_REGISTRY' : meson.current_build_dir() / 'bench_divercontrolsink.registry'}))

# Speed, side by side (issue 7; docs/performance.md): the floor, our cores and elements,
# OpenCV's trackers and motioncells on the same frames in memory, plus scaling, several
# streams, latency and memory (2-10 min on 2 cores). scripts/bench-compare.sh publishes
# its report into docs/. OpenCV's trackers come from the contrib tracking module: without it
# the program is built and run without them.
opencv_tracking_code = '''#include <opencv2/tracking.hpp>
#include <opencv2/tracking/tracking_legacy.hpp>
int main() { return cv::TrackerKCF::create() && cv::legacy::TrackerMOSSE::create() ? 0 : 1; }
'''
have_opencv_tracking = cxx.links(opencv_tracking_code, dependencies : opencv_dep,
  name : 'OpenCV contrib tracking (MOSSE, KCF, CSRT)')
compare_sources = files(
  'bench_compare.cpp',
  'compare/core_chain.cpp',
  'compare/core_runner.cpp',
  'compare/frame_loop.cpp',
  'compare/frame_set.cpp',
  'compare/interleaved.cpp',
  'compare/latency.cpp',
  'compare/measure_set.cpp',
  'compare/memory_floor.cpp',
  'compare/memory_growth.cpp',
  'compare/multi_stream.cpp',
  'compare/pipeline_run.cpp',
  'compare/report.cpp',
  'compare/scaling.cpp',
  'compare/targets.cpp',
  # The elements' own frame views, so the cores read the frames exactly as the elements do.
  '../../plugins/frameaccess.cpp',
)
compare_args = []
if have_opencv_tracking
  compare_sources += files('compare/opencv_trackers.cpp')
  compare_args += '-DWITH_OPENCV_TRACKERS'
endif
bench_compare = executable('bench_compare', compare_sources,
  cpp_args : compare_args,
  dependencies : [divertrack_core_dep, gstdivertrack_dep, gst_dep, gst_video_dep, gst_app_dep,
                  opencv_dep, thread_dep],
  include_directories : [test_common_inc, include_directories('../../plugins')],
  override_options : ['optimization=3'])
# The chain's stages under callgrind (scripts/profile-stages.sh): instructions per frame.
profile_stages = executable('profile_stages', 'profile_stages.cpp', 'compare/core_chain.cpp',
  'compare/frame_loop.cpp', 'compare/frame_set.cpp', 'compare/interleaved.cpp',
  '../../plugins/frameaccess.cpp',
  dependencies : [divertrack_core_dep, gstdivertrack_dep, gst_dep, gst_video_dep, gst_app_dep,
                  opencv_dep, thread_dep],
  include_directories : [test_common_inc, include_directories('../../plugins')],
  override_options : ['optimization=3'])
benchmark('compare', bench_compare, suite : 'compare', timeout : 1200,
  depends : gstdivertrack_plugin,
  args : ['--out', meson.current_build_dir() / 'compare',
          '--fetch', meson.project_source_root() / 'scripts' / 'fetch-vtest.sh',
          '--data-dir', meson.current_build_dir() / 'data'],
  env : environment(gst_test_env_vars + {
    'GST_REGISTRY' : meson.current_build_dir() / 'bench_compare.registry'}))
