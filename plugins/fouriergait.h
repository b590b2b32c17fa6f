// fouriergait: the Fourier gait tracker (Sattar & Dudek) as an in-place video analyser.
#pragma once

#include <gst/gst.h>

#include "diveranalyser.h"

G_BEGIN_DECLS

#define GST_TYPE_FOURIER_GAIT (gst_fourier_gait_get_type())
G_DECLARE_FINAL_TYPE(GstFourierGait, gst_fourier_gait, GST, FOURIER_GAIT, GstDiverAnalyser)

GST_ELEMENT_REGISTER_DECLARE(fouriergait);

G_END_DECLS
