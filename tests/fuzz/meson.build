# Fuzz targets (docs/fuzzing.md). Each target's body is also linked with replay_main.cpp into
# a regular test (suite 'fuzz', any compiler): it replays the committed corpus, crashers
# found so far included, then a short fixed-seed run of generated and mutated inputs. The
# targets call the elements' own glue (plugins/diverframe.h, the divertrack_glue library).
# -Dfuzzing=enabled (clang) adds the libFuzzer binaries fuzz_<target>, linked against a copy
# of libdivertrack built with coverage instrumentation, for long runs.
fuzz_targets = {
  # name : [sources, iterations of the fixed-seed run, largest generated input]
  'analysis' : [files('fuzz_analysis.cpp', 'fuzz_frame.cpp'), '300', '8192'],
  'writers' : [files('fuzz_writers.cpp', 'json_value.cpp'), '20000', '2048'],
  'commands' : [files('fuzz_commands.cpp', 'json_value.cpp'), '20000', '512'],
}

fuzzing = get_option('fuzzing')
if fuzzing.enabled() and cxx.get_id() != 'clang'
  error('-Dfuzzing=enabled needs clang (CC=clang CXX=clang++ meson setup ...)')
endif
fuzz_core_dep = divertrack_core_dep
if fuzzing.enabled()
  # src/ once more, instrumented for libFuzzer's coverage feedback; the plugin keeps the
  # uninstrumented library (a coverage-instrumented .so would need libFuzzer to load).
  fuzz_core_dep = declare_dependency(
    link_with : static_library('divertrack-fuzz', divertrack_sources,
      include_directories : divertrack_inc,
      dependencies : [fftw_dep, opencv_dep],
      cpp_args : ['-fsanitize=fuzzer-no-link', '-fsanitize-coverage-ignorelist='
                  + meson.current_source_dir() / 'coverage-ignorelist.txt'],
      override_options : ['optimization=3']),
    include_directories : divertrack_inc,
    dependencies : [fftw_dep, opencv_dep])
endif

foreach name, target : fuzz_targets
  replay = executable('fuzz_' + name + '_replay', target[0], 'replay_main.cpp',
    dependencies : [divertrack_core_dep, divertrack_glue_dep])
  test(name, replay,
    args : ['--name', name, '--iterations', target[1], '--seed', '1', '--max-length', target[2],
            meson.current_source_dir() / 'corpus' / name],
    suite : 'fuzz', timeout : 600, workdir : meson.current_build_dir())
  if fuzzing.enabled()
    executable('fuzz_' + name, target[0],
      dependencies : [fuzz_core_dep, divertrack_glue_without_core_dep],
      cpp_args : ['-fsanitize=fuzzer'],
      link_args : ['-fsanitize=fuzzer'])
  endif
endforeach
