# Sanitizer builds (scripts/test-sanitize.sh): the uninstrumented system programs that load our
# instrumented plugin, gst-plugin-scanner and the gst-launch-1.0 that the pipeline tests and
# examples run, are wrapped (preload.in). The runtimes to preload are gcc's.
if cc.get_id() != 'gcc'
  error('-Db_sanitize test wrappers preload gcc\'s runtimes: configure with gcc')
endif
sanitizer_runtimes = []
foreach lib : ['asan', 'ubsan']
  sanitizer_runtimes += run_command(cc, '-print-file-name=lib' + lib + '.so',
    check : true).stdout().strip()
endforeach
foreach program : [['gst-plugin-scanner', gst_plugin_scanner],
                   ['gst-launch-1.0', find_program('gst-launch-1.0').full_path()]]
  configure_file(input : 'preload.in', output : program[0],
    configuration : {'PRELOAD' : ':'.join(sanitizer_runtimes), 'PROGRAM' : program[1]})
endforeach
test_plugin_scanner = meson.current_build_dir() / 'gst-plugin-scanner'
test_gst_launch = meson.current_build_dir() / 'gst-launch-1.0'
# The wrapped gst-launch-1.0 first for scripts that find it on PATH.
test_path_env = {'PATH' : meson.current_build_dir() + ':' +
  run_command('sh', '-c', 'printf %s "$PATH"', check : true).stdout()}
