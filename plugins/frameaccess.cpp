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

divertrack::ColorSource ColorSourceFromFrame(const GstVideoFrame *frame) {
  divertrack::ColorSource src;
  const GstVideoFormatInfo *finfo = frame->info.finfo;
  src.width = GST_VIDEO_FRAME_WIDTH(frame);
  src.height = GST_VIDEO_FRAME_HEIGHT(frame);
  if (GST_VIDEO_FORMAT_INFO_IS_RGB(finfo)) {
    src.layout = divertrack::ColorLayout::kPackedRgb;
    src.rgb = static_cast<const uint8_t *>(GST_VIDEO_FRAME_PLANE_DATA(frame, 0));
    src.rgb_stride = GST_VIDEO_FRAME_PLANE_STRIDE(frame, 0);
    src.pixel_step = GST_VIDEO_FRAME_COMP_PSTRIDE(frame, 0);
    src.r_offset = GST_VIDEO_FRAME_COMP_POFFSET(frame, 0);
    src.g_offset = GST_VIDEO_FRAME_COMP_POFFSET(frame, 1);
    src.b_offset = GST_VIDEO_FRAME_COMP_POFFSET(frame, 2);
    return src;
  }
  // Components 1 and 2 are U and V whatever the plane order (YV12) or interleaving (NV21).
  src.layout = divertrack::ColorLayout::kYuv420;
  src.y = static_cast<const uint8_t *>(GST_VIDEO_FRAME_COMP_DATA(frame, 0));
  src.y_stride = GST_VIDEO_FRAME_COMP_STRIDE(frame, 0);
  src.u = static_cast<const uint8_t *>(GST_VIDEO_FRAME_COMP_DATA(frame, 1));
  src.v = static_cast<const uint8_t *>(GST_VIDEO_FRAME_COMP_DATA(frame, 2));
  src.u_stride = GST_VIDEO_FRAME_COMP_STRIDE(frame, 1);
  src.v_stride = GST_VIDEO_FRAME_COMP_STRIDE(frame, 2);
  src.uv_step = GST_VIDEO_FRAME_COMP_PSTRIDE(frame, 1);
  const GstVideoColorimetry &cm = frame->info.colorimetry;
  gdouble kr = 0.299, kb = 0.114;
  if (gst_video_color_matrix_get_Kr_Kb(cm.matrix, &kr, &kb)) {
    src.encoding.kr = kr;
    src.encoding.kb = kb;
  }
  src.encoding.full_range = cm.range == GST_VIDEO_COLOR_RANGE_0_255;
  return src;
}
