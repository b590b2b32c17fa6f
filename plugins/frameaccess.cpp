#include "frameaccess.h"

divertrack::LumaSource LumaSourceFromFrame(const GstVideoFrame *frame) {
  divertrack::LumaSource src;
  const GstVideoFormatInfo *finfo = frame->info.finfo;
  src.width = GST_VIDEO_FRAME_WIDTH(frame);
  src.height = GST_VIDEO_FRAME_HEIGHT(frame);
  src.stride = GST_VIDEO_FRAME_COMP_STRIDE(frame, 0);
  src.pixel_step = GST_VIDEO_FRAME_COMP_PSTRIDE(frame, 0);
  if (GST_VIDEO_FORMAT_INFO_IS_RGB(finfo)) {
    // Components 0, 1, 2 are R, G, B of one packed plane.
    src.layout = divertrack::LumaLayout::kRgb;
    src.data = static_cast<const uint8_t *>(GST_VIDEO_FRAME_PLANE_DATA(frame, 0));
    src.r_offset = GST_VIDEO_FRAME_COMP_POFFSET(frame, 0);
    src.g_offset = GST_VIDEO_FRAME_COMP_POFFSET(frame, 1);
    src.b_offset = GST_VIDEO_FRAME_COMP_POFFSET(frame, 2);
  } else {
    src.layout = divertrack::LumaLayout::kPlanar;
    src.data = static_cast<const uint8_t *>(GST_VIDEO_FRAME_COMP_DATA(frame, 0));
  }
  return src;
}
