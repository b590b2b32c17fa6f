# gstdivertrack-1.0: the public C API for GstDiverMeta.
gstdivertrack_headers = files('gstdivermeta.h')

gstdivertrack_lib = library('gstdivertrack-' + api_version,
  'gstdivermeta.c',
  c_args : ['-DBUILDING_GST_DIVERTRACK'],
  include_directories : config_inc,
  gnu_symbol_visibility : 'hidden',
  version : '0.1.0',
  soversion : '0',
  dependencies : [gst_dep, gst_video_dep, libm_dep],
  install : true,
)

install_headers(gstdivertrack_headers, subdir : 'gstreamer-1.0/gst/divertrack')

gstdivertrack_dep = declare_dependency(
  link_with : gstdivertrack_lib,
  include_directories : include_directories('.'),
  dependencies : [gst_dep, gst_video_dep],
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
