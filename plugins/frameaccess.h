// Views of mapped GstVideoFrames for the core library: plane pointers and strides as the
// frame gives them, never recomputed from the width.
#pragma once

#include <gst/video/video.h>

#include "luma_source.h"

// The 8-bit formats whose luma the analysers read (Y plane, packed Y, or computed from RGB).
#define DIVERTRACK_LUMA_FORMATS                                                              \
  "{ GRAY8, I420, YV12, NV12, NV21, Y42B, Y444, Y41B, YUY2, UYVY, YVYU, RGB, BGR, RGBx, " \
  "BGRx, xRGB, xBGR, RGBA, BGRA, ARGB, ABGR }"

// Luma of a frame mapped READ. For YUV/GRAY formats a view straight into the Y samples; for
// RGB formats the byte offsets of R, G and B so the core computes luma as it reads.
divertrack::LumaSource LumaSourceFromFrame(const GstVideoFrame *frame);
