// Every property, signal and pad template an element of the plugin declares must be named
// in its page, docs/elements/<element>.md (hotdoc's plugin cache is not packaged in Debian
// 12: these pages stand in for it). Usage: test_docs DOCS_DIR
#include <fstream>
#include <sstream>
#include <string>

#include <gst/check/gstcheck.h>

namespace {

std::string g_docs = "docs/elements";

std::string ReadFile(const std::string &path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The page names a thing when it appears as `thing` (code span), as in the tables.
bool Names(const std::string &page, const char *thing) {
  return page.find(std::string("`") + thing + "`") != std::string::npos;
}

}  // namespace

GST_START_TEST(test_every_element_is_documented) {
  GList *features = gst_registry_get_feature_list_by_plugin(gst_registry_get(), "divertrack");
  fail_unless(features != NULL, "divertrack plugin not found");
  int elements = 0;
  for (GList *l = features; l; l = l->next) {
    if (!GST_IS_ELEMENT_FACTORY(l->data))
      continue;
    GstElementFactory *factory = GST_ELEMENT_FACTORY(l->data);
    const char *name = GST_OBJECT_NAME(factory);
    const std::string page = ReadFile(g_docs + "/" + name + ".md");
    fail_if(page.empty(), "no page %s/%s.md", g_docs.c_str(), name);
    GstElement *e = gst_element_factory_create(factory, NULL);
    fail_unless(e != NULL);
    const GType type = G_OBJECT_TYPE(e);
    guint n = 0;
    GParamSpec **specs = g_object_class_list_properties(G_OBJECT_GET_CLASS(e), &n);
    int own = 0;
    for (guint i = 0; i < n; i++) {
      if (specs[i]->owner_type != type)
        continue;  // inherited: the base class documents it
      own++;
      fail_unless(Names(page, specs[i]->name), "%s.md does not document property %s", name,
                  specs[i]->name);
    }
    g_free(specs);
    fail_unless(own > 0, "%s declares no property of its own?", name);
    guint n_signals = 0;
    guint *ids = g_signal_list_ids(type, &n_signals);
    for (guint i = 0; i < n_signals; i++)
      fail_unless(Names(page, g_signal_name(ids[i])), "%s.md does not document signal %s", name,
                  g_signal_name(ids[i]));
    g_free(ids);
    for (const GList *t = gst_element_factory_get_static_pad_templates(factory); t; t = t->next) {
      const GstStaticPadTemplate *tmpl = static_cast<const GstStaticPadTemplate *>(t->data);
      fail_unless(Names(page, tmpl->name_template), "%s.md does not document pad %s", name,
                  tmpl->name_template);
    }
    gst_object_unref(e);
    elements++;
  }
  gst_plugin_feature_list_free(features);
  fail_unless_equals_int(elements, 6);
}
GST_END_TEST;

static Suite *docs_suite(void) {
  Suite *s = suite_create("docs");
  TCase *tc = tcase_create("general");
  suite_add_tcase(s, tc);
  tcase_add_test(tc, test_every_element_is_documented);
  return s;
}

int main(int argc, char **argv) {
  if (argc > 1)
    g_docs = argv[1];
  gst_check_init(&argc, &argv);
  SRunner *sr = srunner_create(docs_suite());
  srunner_run_all(sr, CK_NORMAL);
  const int failed = srunner_ntests_failed(sr);
  srunner_free(sr);
  return failed == 0 ? 0 : 1;
}
