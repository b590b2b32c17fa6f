// Views of mapped GstVideoFrames for the core library: plane pointers and strides as the
// frame gives them, never recomputed from the width.
#pragma once

#include <gst/video/video.h>

#include "common/color_source.h"
#include "common/luma_source.h"

// The 8-bit formats whose luma the analysers read (Y plane, packed Y, or computed from RGB).
#define DIVERTRACK_LUMA_FORMATS                                                           \
  "{ GRAY8, I420, YV12, NV12, NV21, Y42B, Y444, Y41B, YUY2, UYVY, YVYU, RGB, BGR, RGBx, " \
  "BGRx, xRGB, xBGR, RGBA, BGRA, ARGB, ABGR }"

// Luma of a frame mapped READ. For YUV/GRAY formats a view straight into the Y samples; for
// RGB formats the byte offsets of R, G and B so the core computes luma as it reads.
divertrack::LumaSource LumaSourceFromFrame(const GstVideoFrame *frame);

// The 8-bit formats the colour analysers read: 4:2:0 YUV (classified at chroma resolution)
// and packed RGB.
#define DIVERTRACK_COLOR_FORMATS \
  "{ I420, YV12, NV12, NV21, RGB, BGR, RGBx, BGRx, xRGB, xBGR, RGBA, BGRA, ARGB, ABGR }"

// Colour view of a frame mapped READ, in one of DIVERTRACK_COLOR_FORMATS: plane pointers,
// strides and the YUV matrix and range as the frame's info gives them.
divertrack::ColorSource ColorSourceFromFrame(const GstVideoFrame *frame);
