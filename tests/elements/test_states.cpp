// Every element of the divertrack plugin through every state change and back, the way
// gstreamer/tests/check/generic/states.c does it for upstream plugins.
#include <gst/check/gstcheck.h>

static GList *plugin_elements(void) {
  GstPlugin *plugin = gst_registry_find_plugin(gst_registry_get(), "divertrack");
  fail_unless(plugin != NULL, "divertrack plugin not found");
  GList *features = gst_registry_get_feature_list_by_plugin(gst_registry_get(), "divertrack");
  gst_object_unref(plugin);
  GList *names = NULL;
  for (GList *l = features; l; l = l->next)
    if (GST_IS_ELEMENT_FACTORY(l->data))
      names = g_list_prepend(names, g_strdup(GST_OBJECT_NAME(l->data)));
  gst_plugin_feature_list_free(features);
  return names;
}

GST_START_TEST(test_state_changes_up_and_down) {
  GList *names = plugin_elements();
  fail_unless(names != NULL);
  for (GList *l = names; l; l = l->next) {
    const gchar *name = (const gchar *)l->data;
    GST_INFO("cycling %s", name);
    GstElement *e = gst_element_factory_make(name, NULL);
    fail_unless(e != NULL, "cannot make %s", name);
    const GstState states[] = {
        GST_STATE_READY, GST_STATE_PAUSED, GST_STATE_PLAYING, GST_STATE_PAUSED,  GST_STATE_READY,
        GST_STATE_NULL,  GST_STATE_PAUSED, GST_STATE_NULL,    GST_STATE_PLAYING, GST_STATE_NULL};
    for (GstState s : states) {
      GstStateChangeReturn r = gst_element_set_state(e, s);
      fail_if(r == GST_STATE_CHANGE_FAILURE, "%s failed going to %s", name,
              gst_element_state_get_name(s));
      if (r == GST_STATE_CHANGE_ASYNC) {
        // Sinks preroll asynchronously; unlinked they never complete, which is fine.
        gst_element_set_state(e, GST_STATE_NULL);
      }
    }
    gst_object_unref(e);
  }
  g_list_free_full(names, g_free);
}
GST_END_TEST;

static Suite *states_suite(void) {
  Suite *s = suite_create("states");
  TCase *tc = tcase_create("general");
  suite_add_tcase(s, tc);
  tcase_add_test(tc, test_state_changes_up_and_down);
  return s;
}

GST_CHECK_MAIN(states);
