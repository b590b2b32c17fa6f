// divertestsrc: deterministic synthetic underwater diver scenes with ground truth
// (GstDiverMeta's truth section on every buffer).
#pragma once

#include <gst/base/gstpushsrc.h>
#include <gst/gst.h>

G_BEGIN_DECLS

#define GST_TYPE_DIVER_TEST_SRC (gst_diver_test_src_get_type())
G_DECLARE_FINAL_TYPE(GstDiverTestSrc, gst_diver_test_src, GST, DIVER_TEST_SRC, GstPushSrc)

#define GST_TYPE_DIVER_TEST_SRC_SCENARIO (gst_diver_test_src_scenario_get_type())
GType gst_diver_test_src_scenario_get_type(void);
#define GST_TYPE_DIVER_TEST_SRC_FIN_COLOR (gst_diver_test_src_fin_color_get_type())
GType gst_diver_test_src_fin_color_get_type(void);
#define GST_TYPE_DIVER_TEST_SRC_BACKDROP (gst_diver_test_src_backdrop_get_type())
GType gst_diver_test_src_backdrop_get_type(void);
#define GST_TYPE_DIVER_TEST_SRC_CAUSTIC_STYLE (gst_diver_test_src_caustic_style_get_type())
GType gst_diver_test_src_caustic_style_get_type(void);
#define GST_TYPE_DIVER_TEST_SRC_PLANT_COLOR (gst_diver_test_src_plant_color_get_type())
GType gst_diver_test_src_plant_color_get_type(void);
#define GST_TYPE_DIVER_TEST_SRC_FISH_COLOR (gst_diver_test_src_fish_color_get_type())
GType gst_diver_test_src_fish_color_get_type(void);

GST_ELEMENT_REGISTER_DECLARE(divertestsrc);

G_END_DECLS
