project('gst-divertrack', 'c', 'cpp',
  version : '0.1.0',
  license : 'LGPL-2.1-or-later',
  meson_version : '>= 1.0.0',
  default_options : [
    'c_std=c11',
    'cpp_std=c++17',
    'warning_level=2',
    'buildtype=debugoptimized',
    # GStreamer scans only its own plugin directory (and ~/.local/share/gstreamer-1.0/plugins),
    # and PyGObject only its own typelib directory: Debian's are under /usr. Installing to
    # meson's usual /usr/local would leave gst-inspect-1.0 and Python blind to ours. Another
    # prefix works with GST_PLUGIN_PATH and GI_TYPELIB_PATH (the summary says so).
    'prefix=/usr',
  ])

api_version = '1.0'
gst_req = '>= 1.22.0'

cc = meson.get_compiler('c')
cxx = meson.get_compiler('cpp')

# GLib/GStreamer headers trip -Wunused-parameter in every vfunc; keep the rest strict.
common_warnings = ['-Wno-unused-parameter', '-Wno-missing-field-initializers']
add_project_arguments(cc.get_supported_arguments(common_warnings), language : 'c')
add_project_arguments(cxx.get_supported_arguments(common_warnings), language : 'cpp')

gst_dep = dependency('gstreamer-1.0', version : gst_req)
gst_base_dep = dependency('gstreamer-base-1.0', version : gst_req)
gst_video_dep = dependency('gstreamer-video-1.0', version : gst_req)
gst_check_dep = dependency('gstreamer-check-1.0', version : gst_req, required : get_option('tests'))
fftw_dep = dependency('fftw3')
opencv_dep = dependency('opencv4', version : '>= 4.5')
thread_dep = dependency('threads')
libm_dep = cc.find_library('m', required : false)

plugins_install_dir = get_option('libdir') / 'gstreamer-1.0'
gst_plugins_system_dir = gst_dep.get_variable('pluginsdir')
gst_plugin_scanner = gst_dep.get_variable('pluginscannerdir') / 'gst-plugin-scanner'

cdata = configuration_data()
cdata.set_quoted('PACKAGE', meson.project_name())
cdata.set_quoted('PACKAGE_VERSION', meson.project_version())
cdata.set_quoted('GST_PACKAGE_NAME', 'gst-divertrack')
cdata.set_quoted('GST_PACKAGE_ORIGIN', 'Unknown package origin')
cdata.set_quoted('GST_LICENSE', 'LGPL')
configure_file(output : 'config.h', configuration : cdata)
config_inc = include_directories('.')
add_project_arguments('-DHAVE_CONFIG_H', language : ['c', 'cpp'])

subdir('src')
subdir('gst')
subdir('plugins')
if get_option('examples').allowed()
  subdir('examples')
endif
if get_option('tests').allowed()
  subdir('tests')
endif

# `meson devenv -C build`: GStreamer, PyGObject, the dynamic linker and pkg-config find this
# build's plugin, typelib, library and (uninstalled) pkg-config file.
devenv = environment()
devenv.prepend('GST_PLUGIN_PATH', plugin_build_dir)
devenv.prepend('GI_TYPELIB_PATH', gir_build_dir)
devenv.prepend('LD_LIBRARY_PATH', gir_build_dir)
devenv.prepend('PKG_CONFIG_PATH', meson.global_build_root() / 'meson-uninstalled')
meson.add_devenv(devenv)

prefix = get_option('prefix')
plugins_found_by_gst = prefix / plugins_install_dir == gst_plugins_system_dir
summary({
  'prefix' : prefix,
  'plugin' : prefix / plugins_install_dir,
  'found by GStreamer without GST_PLUGIN_PATH' : plugins_found_by_gst,
  'introspection (typelib)' : gir_dep.found(),
}, section : 'Install', bool_yn : true)
if not plugins_found_by_gst
  warning('the plugin installs to @0@, which GStreamer (@1@) does not scan: '.format(
    prefix / plugins_install_dir, gst_plugins_system_dir) +
    'set GST_PLUGIN_PATH (and GI_TYPELIB_PATH for Python), or use --prefix=@0@'.format(
      gst_dep.get_variable('prefix')))
endif
