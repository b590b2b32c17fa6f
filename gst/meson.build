# gstdivertrack-1.0: the public C API for GstDiverMeta and the diver-control event.
gstdivertrack_headers = files('gstdivermeta.h', 'gstdivercontrol.h',
  'gstdivertrack-prelude.h')

gstdivertrack_lib = library('gstdivertrack-' + api_version,
  'gstdivermeta.c', 'gstdivercontrol.c',
  c_args : ['-DBUILDING_GST_DIVERTRACK'],
  include_directories : config_inc,
  gnu_symbol_visibility : 'hidden',
  version : '0.1.0',
  soversion : '0',
  dependencies : [gst_dep, gst_video_dep, libm_dep],
  install : true,
)

install_headers(gstdivertrack_headers, subdir : 'gstreamer-1.0/gst/divertrack')

# GstDivertrack-1.0.gir and .typelib, so that Python (PyGObject) and other bindings can read
# GstDiverMeta: GstDivertrack.buffer_get_diver_meta(buffer).get_track() and so on.
gir_sources = []
gir_dep = dependency('gobject-introspection-1.0', required : get_option('introspection'))
if gir_dep.found()
  gnome = import('gnome')
  gstdivertrack_gir = gnome.generate_gir(gstdivertrack_lib,
    sources : ['gstdivermeta.c', 'gstdivercontrol.c', gstdivertrack_headers],
    namespace : 'GstDivertrack',
    nsversion : api_version,
    identifier_prefix : 'Gst',
    symbol_prefix : 'gst',
    export_packages : 'gstreamer-divertrack-' + api_version,
    includes : ['Gst-1.0', 'GstVideo-1.0'],
    header : ['gstdivermeta.h', 'gstdivercontrol.h'],
    dependencies : [gst_dep, gst_video_dep],
    # As upstream's libraries do: the scanner's dumper calls our get_type functions, and the
    # meta API type needs an initialised GStreamer (with an empty registry, no plugin scan).
    extra_args : ['--quiet', '--warn-all',
      '--add-init-section=extern void gst_init(gint*,gchar**);' +
      'g_setenv("GST_REGISTRY_1.0", "@0@", TRUE);'.format(meson.current_build_dir() / 'gir_empty_registry.reg') +
      'g_setenv("GST_PLUGIN_PATH_1_0", "", TRUE);' +
      'g_setenv("GST_PLUGIN_SYSTEM_PATH_1_0", "", TRUE);' +
      'gst_init(NULL,NULL);'],
    fatal_warnings : true,
    install : true,
  )
  gir_sources += gstdivertrack_gir
endif
gir_build_dir = meson.current_build_dir()

gstdivertrack_dep = declare_dependency(
  link_with : gstdivertrack_lib,
  include_directories : include_directories('.'),
  dependencies : [gst_dep, gst_video_dep],
  sources : gir_sources,
)
meson.override_dependency('gstreamer-divertrack-' + api_version, gstdivertrack_dep)

pkgconfig = import('pkgconfig')
pkgconfig.generate(gstdivertrack_lib,
  name : 'gstreamer-divertrack-' + api_version,
  filebase : 'gstreamer-divertrack-' + api_version,
  description : 'GstDiverMeta: diver tracking metadata for GStreamer',
  subdirs : ['gstreamer-1.0/gst/divertrack'],
  requires : ['gstreamer-1.0', 'gstreamer-video-1.0'],
)
