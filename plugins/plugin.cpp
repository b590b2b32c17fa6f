// The divertrack plugin: registers every element of gst-divertrack.
#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include <gst/gst.h>

#include "colorblob.h"
#include "divercontrolsink.h"
#include "diverfuse.h"
#include "diveroverlay.h"
#include "divertestsrc.h"
#include "fouriergait.h"

static gboolean plugin_init(GstPlugin *plugin) {
  gboolean ok = FALSE;
  ok |= GST_ELEMENT_REGISTER(fouriergait, plugin);
  ok |= GST_ELEMENT_REGISTER(colorblob, plugin);
  ok |= GST_ELEMENT_REGISTER(diverfuse, plugin);
  ok |= GST_ELEMENT_REGISTER(diveroverlay, plugin);
  ok |= GST_ELEMENT_REGISTER(divertestsrc, plugin);
  ok |= GST_ELEMENT_REGISTER(divercontrolsink, plugin);
  return ok;
}

GST_PLUGIN_DEFINE(GST_VERSION_MAJOR, GST_VERSION_MINOR, divertrack,
                  "Find and follow scuba divers by the periodic motion of their fins", plugin_init,
                  PACKAGE_VERSION, GST_LICENSE, GST_PACKAGE_NAME, GST_PACKAGE_ORIGIN)
