// fouriergait: the Fourier gait tracker (Sattar & Dudek) as an in-place video analyser.
#pragma once

#include <gst/base/gstbasetransform.h>
#include <gst/gst.h>

G_BEGIN_DECLS

#define GST_TYPE_FOURIER_GAIT (gst_fourier_gait_get_type())
G_DECLARE_FINAL_TYPE(GstFourierGait, gst_fourier_gait, GST, FOURIER_GAIT, GstBaseTransform)

GST_ELEMENT_REGISTER_DECLARE(fouriergait);

G_END_DECLS
