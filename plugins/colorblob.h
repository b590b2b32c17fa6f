// colorblob: flipper-colour segmentation and blobs as an in-place video analyser.
#pragma once

#include <gst/gst.h>

#include "diveranalyser.h"

G_BEGIN_DECLS

#define GST_TYPE_COLOR_BLOB (gst_color_blob_get_type())
G_DECLARE_FINAL_TYPE(GstColorBlob, gst_color_blob, GST, COLOR_BLOB, GstDiverAnalyser)

#define GST_TYPE_COLOR_BLOB_PRESET (gst_color_blob_preset_get_type())
GType gst_color_blob_preset_get_type(void);
#define GST_TYPE_COLOR_BLOB_WHITE_BALANCE (gst_color_blob_white_balance_get_type())
GType gst_color_blob_white_balance_get_type(void);

GST_ELEMENT_REGISTER_DECLARE(colorblob);

G_END_DECLS
