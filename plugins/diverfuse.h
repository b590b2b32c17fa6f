// diverfuse: fuses gait and colour evidence into one diver track.
#pragma once

#include <gst/gst.h>

#include "diveranalyser.h"

G_BEGIN_DECLS

#define GST_TYPE_DIVER_FUSE (gst_diver_fuse_get_type())
G_DECLARE_FINAL_TYPE(GstDiverFuse, gst_diver_fuse, GST, DIVER_FUSE, GstDiverAnalyser)

#define GST_TYPE_DIVER_FUSE_MODE (gst_diver_fuse_mode_get_type())
GType gst_diver_fuse_mode_get_type(void);

GST_ELEMENT_REGISTER_DECLARE(diverfuse);

G_END_DECLS
