# The glue the elements share with the fuzz harness (tests/fuzz): the converter between
# GstDiverMeta and the core's frame type, and the per-frame steps built on it. Compiled
# against the core's headers only, so that each user links the core it wants (the fuzz
# targets an instrumented one).
divertrack_glue = static_library('divertrack_glue', 'diverframe.cpp',
  include_directories : config_inc,
  dependencies : [gst_dep, gstdivertrack_dep,
                  divertrack_core_dep.partial_dependency(compile_args : true, includes : true)],
  gnu_symbol_visibility : 'hidden',
  pic : true,
)
divertrack_glue_without_core_dep = declare_dependency(
  link_with : divertrack_glue,
  include_directories : include_directories('.'),
  dependencies : [gst_dep, gstdivertrack_dep],
)
divertrack_glue_dep = declare_dependency(
  dependencies : [divertrack_glue_without_core_dep, divertrack_core_dep],
)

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
  dependencies : [gst_dep, gst_base_dep, gst_video_dep, divertrack_glue_dep],
  gnu_symbol_visibility : 'hidden',
  install : true,
  install_dir : plugins_install_dir,
)
plugin_build_dir = meson.current_build_dir()
