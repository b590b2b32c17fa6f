/* The export macro shared by the gst-divertrack headers, as upstream's *-prelude.h. */
#ifndef __GST_DIVERTRACK_PRELUDE_H__
#define __GST_DIVERTRACK_PRELUDE_H__

#ifndef GST_DIVERTRACK_API
#if defined(BUILDING_GST_DIVERTRACK) && defined(__GNUC__)
#define GST_DIVERTRACK_API __attribute__((visibility("default"))) extern
#else
#define GST_DIVERTRACK_API extern
#endif
#endif

#endif /* __GST_DIVERTRACK_PRELUDE_H__ */
