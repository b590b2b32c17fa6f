# The divertrack plugin: one .cpp/.h pair per element; thin wrappers over src/.
plugin_sources = files(
  'colorblob.cpp',
  'diveranalyser.cpp',
  'divercontrolsink.cpp',
  'diverfuse.cpp',
  'divertestsrc.cpp',
  'diveroverlay.cpp',
  'elementmessage.cpp',
  'fouriergait.cpp',
  'frameaccess.cpp',
  'plugin.cpp',
  'timestamporder.cpp',
)

gstdivertrack_plugin = shared_library('gstdivertrack',
  plugin_sources,
  include_directories : config_inc,
  dependencies : [gst_dep, gst_base_dep, gst_video_dep, gstdivertrack_dep, divertrack_core_dep],
  gnu_symbol_visibility : 'hidden',
  install : true,
  install_dir : plugins_install_dir,
)
plugin_build_dir = meson.current_build_dir()
