# divertrack-batch (scripts/batch.sh, docs/batch.md): the summary of a track on hand-made
# records; then on a 22-file archive made with divertestsrc (tests/batch/make_archive.py):
# GNU parallel with -j 2, killed and resumed; the report in headless Chromium; a Slurm job
# array on a single-node cluster started for the test. Each test has its own work folder;
# they share the archive (made once per build tree, under a lock).
test('batch-track-summary', python3_prog, args : [files('test_track_summary.py')],
  suite : ['batch', 'interpreted'], timeout : 60)

batch_tests = {
  'batch-parallel-resume' : ['test_batch_resume.py', 600],
  'batch-report-browser' : ['test_batch_report.py', 300],
  'batch-slurm' : ['test_batch_slurm.py', 600],
  'batch-edge-cases' : ['test_batch_edge_cases.py', 300],
}
foreach name, spec : batch_tests
  if python_gi.found()
    test(name, python_gi,
      args : [files(spec[0]), meson.current_build_dir() / 'work-' + name,
              meson.current_build_dir() / 'archive'],
      suite : ['batch', 'interpreted'], timeout : spec[1],
      depends : [gstdivertrack_plugin],
      env : environment(gst_test_env_vars + {
        'GST_REGISTRY' : meson.current_build_dir() / name + '.registry',
        'PYTHONDONTWRITEBYTECODE' : '1',
      }))
  else
    test(name, python3_prog, args : python_gi_skip, suite : ['batch'])
  endif
endforeach

# Throughput in files and video-hours per hour (docs/batch.md): meson test --benchmark --suite batch
if python_gi.found()
  benchmark('batch-throughput', python_gi,
    args : [files('bench_batch_throughput.py'), meson.current_build_dir() / 'work-throughput'],
    suite : ['batch'], timeout : 3600, depends : [gstdivertrack_plugin],
    env : environment(gst_test_env_vars + {
      'GST_REGISTRY' : meson.current_build_dir() / 'batch-throughput.registry',
      'PYTHONDONTWRITEBYTECODE' : '1',
    }))
endif
