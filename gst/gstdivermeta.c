#ifdef HAVE_CONFIG_H
#include "config.h"
#endif

#include "gstdivermeta.h"

#include <math.h>

#include <string.h>

/**
 * gst_diver_meta_sections_get_type:
 *
 * Returns: the #GType of #GstDiverMetaSections
 *
 * Since: 0.1
 */
GType gst_diver_meta_sections_get_type(void) {
  static gsize id = 0;
  static const GFlagsValue values[] = {{GST_DIVER_META_SECTION_GAIT, "Gait candidates", "gait"},
                                       {GST_DIVER_META_SECTION_BLOBS, "Colour blobs", "blobs"},
                                       {GST_DIVER_META_SECTION_TRACK, "Fused diver track", "track"},
                                       {GST_DIVER_META_SECTION_TRUTH, "Ground truth", "truth"},
                                       {0, NULL, NULL}};
  if (g_once_init_enter(&id))
    g_once_init_leave(&id, g_flags_register_static("GstDiverMetaSections", values));
  return (GType)id;
}

static const GEnumValue track_state_values[] = {
    {GST_DIVER_TRACK_STATE_SEARCHING, "Searching", "searching"},
    {GST_DIVER_TRACK_STATE_TRACKING, "Tracking", "tracking"},
    {GST_DIVER_TRACK_STATE_COASTING, "Coasting", "coasting"},
    {GST_DIVER_TRACK_STATE_LOST, "Lost", "lost"},
    {0, NULL, NULL}};

static const GEnumValue track_source_values[] = {
    {GST_DIVER_TRACK_SOURCE_FUSED, "Gait and colour", "fused"},
    {GST_DIVER_TRACK_SOURCE_GAIT, "Gait only", "gait"},
    {GST_DIVER_TRACK_SOURCE_COLOR, "Colour only", "color"},
    {0, NULL, NULL}};

static const GEnumValue gait_kind_values[] = {
    {GST_DIVER_GAIT_KIND_CELL, "Sampling cell", "cell"},
    {GST_DIVER_GAIT_KIND_CROSSING, "Crossing swimmer", "crossing"},
    {0, NULL, NULL}};

/**
 * gst_diver_track_state_get_type:
 *
 * Returns: the #GType of #GstDiverTrackState
 *
 * Since: 0.1
 */
GType gst_diver_track_state_get_type(void) {
  static gsize id = 0;
  if (g_once_init_enter(&id))
    g_once_init_leave(&id, g_enum_register_static("GstDiverTrackState", track_state_values));
  return (GType)id;
}

/**
 * gst_diver_track_source_get_type:
 *
 * Returns: the #GType of #GstDiverTrackSource
 *
 * Since: 0.1
 */
GType gst_diver_track_source_get_type(void) {
  static gsize id = 0;
  if (g_once_init_enter(&id))
    g_once_init_leave(&id, g_enum_register_static("GstDiverTrackSource", track_source_values));
  return (GType)id;
}

/**
 * gst_diver_gait_kind_get_type:
 *
 * Returns: the #GType of #GstDiverGaitKind
 *
 * Since: 0.1
 */
GType gst_diver_gait_kind_get_type(void) {
  static gsize id = 0;
  if (g_once_init_enter(&id))
    g_once_init_leave(&id, g_enum_register_static("GstDiverGaitKind", gait_kind_values));
  return (GType)id;
}

static const gchar *nick_of(const GEnumValue *values, gint value) {
  for (; values->value_nick; values++)
    if (values->value == value)
      return values->value_nick;
  return NULL;
}

/**
 * gst_diver_track_state_get_nick:
 * @state: a #GstDiverTrackState
 *
 * Returns: (nullable): "searching", "tracking", "coasting" or "lost"; NULL when invalid
 *
 * Since: 0.1
 */
const gchar *gst_diver_track_state_get_nick(GstDiverTrackState state) {
  return nick_of(track_state_values, state);
}

/**
 * gst_diver_track_source_get_nick:
 * @source: a #GstDiverTrackSource
 *
 * Returns: (nullable): "fused", "gait" or "color"; NULL when invalid
 *
 * Since: 0.1
 */
const gchar *gst_diver_track_source_get_nick(GstDiverTrackSource source) {
  return nick_of(track_source_values, source);
}

/**
 * gst_diver_gait_kind_get_nick:
 * @kind: a #GstDiverGaitKind
 *
 * Returns: (nullable): "cell" or "crossing"; NULL when invalid
 *
 * Since: 0.1
 */
const gchar *gst_diver_gait_kind_get_nick(GstDiverGaitKind kind) {
  return nick_of(gait_kind_values, kind);
}

/**
 * gst_diver_meta_api_get_type:
 *
 * Returns: the #GType of the GstDiverMeta API, for gst_buffer_get_meta() and meta queries
 *
 * Since: 0.1
 */
GType gst_diver_meta_api_get_type(void) {
  static gsize type = 0;
  /* video + size: videoconvert and videoscale keep the meta and call our SCALE transform. */
  static const gchar *tags[] = {GST_META_TAG_VIDEO_STR, GST_META_TAG_VIDEO_SIZE_STR, NULL};
  if (g_once_init_enter(&type))
    g_once_init_leave(&type, gst_meta_api_type_register("GstDiverMetaAPI", tags));
  return (GType)type;
}

static gboolean gst_diver_meta_init(GstMeta *meta, gpointer params, GstBuffer *buffer) {
  GstDiverMeta *dmeta = (GstDiverMeta *)meta;
  memset((guint8 *)dmeta + sizeof(GstMeta), 0, sizeof(GstDiverMeta) - sizeof(GstMeta));
  return TRUE;
}

static void gst_diver_meta_free(GstMeta *meta, GstBuffer *buffer) {
  GstDiverMeta *dmeta = (GstDiverMeta *)meta;
  g_free(dmeta->gait_scores);
  dmeta->gait_scores = NULL;
  g_free(dmeta->gait_spectrum);
  dmeta->gait_spectrum = NULL;
  g_free(dmeta->blob_mask);
  dmeta->blob_mask = NULL;
}

/* Nearest-neighbour resampling of a blob mask to width x height (tightly packed). */
static guint8 *scale_mask(const guint8 *src, guint src_w, guint src_h, guint src_stride,
                          guint width, guint height) {
  guint8 *dst = g_malloc((gsize)width * height);
  guint x, y;
  for (y = 0; y < height; y++) {
    const guint8 *row = src + (gsize)((guint64)y * src_h / height) * src_stride;
    for (x = 0; x < width; x++)
      dst[(gsize)y * width + x] = row[(guint64)x * src_w / width];
  }
  return dst;
}

static void scale_rect(GstVideoRectangle *r, gdouble sx, gdouble sy) {
  /* Scale the edges, not the size, so adjacent boxes stay adjacent; round half up also for
   * edges left of or above the frame (a cast would round those toward zero). */
  gint x0 = (gint)floor(r->x * sx + 0.5), y0 = (gint)floor(r->y * sy + 0.5);
  gint x1 = (gint)floor((r->x + r->w) * sx + 0.5), y1 = (gint)floor((r->y + r->h) * sy + 0.5);
  r->x = x0;
  r->y = y0;
  r->w = x1 - x0;
  r->h = y1 - y0;
}

/* Copies (and scales) the sections @src holds into @dst, section by section: when @dst
 * already carries a meta, the sections @src lacks are kept rather than wiped. */
static void gst_diver_meta_copy_into(GstDiverMeta *dst, const GstDiverMeta *src, gdouble sx,
                                     gdouble sy) {
  const gboolean scale = sx != 1.0 || sy != 1.0;
  guint i;

  if (src->sections & GST_DIVER_META_SECTION_GAIT) {
    guint n_scores = src->gait_grid.columns * src->gait_grid.rows;
    g_free(dst->gait_scores);
    g_free(dst->gait_spectrum);
    dst->n_gait_candidates = src->n_gait_candidates;
    memcpy(dst->gait_candidates, src->gait_candidates, sizeof(dst->gait_candidates));
    dst->gait_grid = src->gait_grid;
    dst->gait_scores =
        src->gait_scores ? g_memdup2(src->gait_scores, (gsize)n_scores * sizeof(gfloat)) : NULL;
    dst->gait_spectrum =
        src->gait_spectrum
            ? g_memdup2(src->gait_spectrum, (gsize)src->n_gait_spectrum * sizeof(gfloat))
            : NULL;
    dst->n_gait_spectrum = src->n_gait_spectrum;
    dst->gait_spectrum_bin_hz = src->gait_spectrum_bin_hz;
    if (scale) {
      for (i = 0; i < dst->n_gait_candidates; i++)
        scale_rect(&dst->gait_candidates[i].box, sx, sy);
      dst->gait_grid.origin_x *= sx;
      dst->gait_grid.origin_y *= sy;
      dst->gait_grid.step_x *= sx;
      dst->gait_grid.step_y *= sy;
      dst->gait_grid.cell_width *= sx;
      dst->gait_grid.cell_height *= sy;
    }
  }

  if (src->sections & GST_DIVER_META_SECTION_BLOBS) {
    g_free(dst->blob_mask);
    dst->blob_mask = NULL;
    dst->n_blobs = src->n_blobs;
    memcpy(dst->blobs, src->blobs, sizeof(dst->blobs));
    dst->blob_mask_width = src->blob_mask_width;
    dst->blob_mask_height = src->blob_mask_height;
    dst->blob_mask_stride = src->blob_mask_stride;
    if (src->blob_mask && scale) {
      /* The mask covers the whole frame at its own resolution: keep its ratio to the frame. */
      guint w = MAX((guint)(src->blob_mask_width * sx + 0.5), 1);
      guint h = MAX((guint)(src->blob_mask_height * sy + 0.5), 1);
      dst->blob_mask = scale_mask(src->blob_mask, src->blob_mask_width, src->blob_mask_height,
                                  src->blob_mask_stride, w, h);
      dst->blob_mask_width = dst->blob_mask_stride = w;
      dst->blob_mask_height = h;
    } else if (src->blob_mask) {
      dst->blob_mask =
          g_memdup2(src->blob_mask, (gsize)src->blob_mask_stride * src->blob_mask_height);
    }
    if (scale) {
      for (i = 0; i < dst->n_blobs; i++) {
        GstDiverBlob *b = &dst->blobs[i];
        scale_rect(&b->box, sx, sy);
        b->cx *= sx;
        b->cy *= sy;
        b->area = (guint)(b->area * sx * sy + 0.5);
      }
    }
  }

  if (src->sections & GST_DIVER_META_SECTION_TRACK) {
    dst->n_tracks = src->n_tracks;
    for (i = 0; i < src->n_tracks; i++) {
      GstDiverTrack *t = &dst->tracks[i];
      *t = src->tracks[i];
      if (scale) {
        scale_rect(&t->box, sx, sy);
        t->cx *= sx;
        t->cy *= sy;
        t->vx *= sx;
        t->vy *= sy;
      }
    }
  }

  if (src->sections & GST_DIVER_META_SECTION_TRUTH) {
    dst->truth = src->truth;
    if (scale) {
      scale_rect(&dst->truth.diver, sx, sy);
      scale_rect(&dst->truth.fins, sx, sy);
      scale_rect(&dst->truth.buddy, sx, sy);
    }
  }

  dst->sections |= src->sections;
}

static gboolean gst_diver_meta_transform(GstBuffer *dest, GstMeta *meta, GstBuffer *buffer,
                                         GQuark type, gpointer data) {
  GstDiverMeta *src = (GstDiverMeta *)meta, *dst;
  gdouble sx = 1.0, sy = 1.0;

  if (GST_META_TRANSFORM_IS_COPY(type)) {
    /* A region copy keeps the same pixels' coordinates: copy as is. */
  } else if (GST_VIDEO_META_TRANSFORM_IS_SCALE(type)) {
    GstVideoMetaTransform *trans = (GstVideoMetaTransform *)data;
    gint in_w = GST_VIDEO_INFO_WIDTH(trans->in_info);
    gint in_h = GST_VIDEO_INFO_HEIGHT(trans->in_info);
    if (in_w <= 0 || in_h <= 0)
      return FALSE;
    sx = (gdouble)GST_VIDEO_INFO_WIDTH(trans->out_info) / in_w;
    sy = (gdouble)GST_VIDEO_INFO_HEIGHT(trans->out_info) / in_h;
  } else {
    return FALSE; /* other transforms would move pixels we cannot follow */
  }

  dst = gst_buffer_get_diver_meta(dest);
  if (!dst)
    dst = (GstDiverMeta *)gst_buffer_add_meta(dest, GST_DIVER_META_INFO, NULL);
  if (!dst)
    return FALSE;
  gst_diver_meta_copy_into(dst, src, sx, sy);
  return TRUE;
}

/**
 * gst_diver_meta_get_info:
 *
 * Returns: (transfer none): the registered #GstMetaInfo of #GstDiverMeta
 *
 * Since: 0.1
 */
const GstMetaInfo *gst_diver_meta_get_info(void) {
  static const GstMetaInfo *info = NULL;
  if (g_once_init_enter((GstMetaInfo **)&info)) {
    const GstMetaInfo *mi =
        gst_meta_register(GST_DIVER_META_API_TYPE, "GstDiverMeta", sizeof(GstDiverMeta),
                          gst_diver_meta_init, gst_diver_meta_free, gst_diver_meta_transform);
    g_once_init_leave((GstMetaInfo **)&info, (GstMetaInfo *)mi);
  }
  return info;
}

/**
 * gst_buffer_get_diver_meta:
 * @buffer: a #GstBuffer
 *
 * Returns: (transfer none) (nullable): the buffer's #GstDiverMeta, or NULL
 *
 * Since: 0.1
 */
GstDiverMeta *gst_buffer_get_diver_meta(GstBuffer *buffer) {
  g_return_val_if_fail(GST_IS_BUFFER(buffer), NULL);
  return (GstDiverMeta *)gst_buffer_get_meta(buffer, GST_DIVER_META_API_TYPE);
}

/**
 * gst_buffer_add_diver_meta:
 * @buffer: a writable #GstBuffer without a #GstDiverMeta
 *
 * Adds an empty #GstDiverMeta. A buffer carries at most one: to add a section to the meta
 * an element upstream may have attached, use gst_buffer_get_or_add_diver_meta().
 *
 * Returns: (transfer none) (nullable): the new meta, or NULL when @buffer is not writable or
 *   already has one
 *
 * Since: 0.1
 */
GstDiverMeta *gst_buffer_add_diver_meta(GstBuffer *buffer) {
  g_return_val_if_fail(GST_IS_BUFFER(buffer), NULL);
  g_return_val_if_fail(gst_buffer_is_writable(buffer), NULL);
  g_return_val_if_fail(gst_buffer_get_diver_meta(buffer) == NULL, NULL);
  return (GstDiverMeta *)gst_buffer_add_meta(buffer, GST_DIVER_META_INFO, NULL);
}

/**
 * gst_buffer_get_or_add_diver_meta:
 * @buffer: a writable #GstBuffer
 *
 * Returns the buffer's #GstDiverMeta, adding an empty one first when it has none, so that
 * each element can add its section to the one meta a buffer carries. The meta is only
 * handed out for writing when the buffer is writable.
 *
 * Returns: (transfer none) (nullable): the buffer's #GstDiverMeta, or NULL when @buffer is
 *   not writable
 *
 * Since: 0.1
 */
GstDiverMeta *gst_buffer_get_or_add_diver_meta(GstBuffer *buffer) {
  GstDiverMeta *meta;
  g_return_val_if_fail(GST_IS_BUFFER(buffer), NULL);
  g_return_val_if_fail(gst_buffer_is_writable(buffer), NULL);
  meta = gst_buffer_get_diver_meta(buffer);
  return meta ? meta : (GstDiverMeta *)gst_buffer_add_meta(buffer, GST_DIVER_META_INFO, NULL);
}

/**
 * gst_diver_meta_has_section:
 * @meta: a #GstDiverMeta
 * @section: one or more #GstDiverMetaSections
 *
 * Returns: TRUE when every section in @section is present (FALSE for none)
 *
 * Since: 0.1
 */
gboolean gst_diver_meta_has_section(const GstDiverMeta *meta, GstDiverMetaSections section) {
  g_return_val_if_fail(meta != NULL, FALSE);
  return (meta->sections & section) == section && section != 0;
}

/**
 * gst_diver_meta_begin_gait:
 * @meta: a #GstDiverMeta
 *
 * Marks the gait section present and empties it (candidates and grid).
 *
 * Since: 0.1
 */
void gst_diver_meta_begin_gait(GstDiverMeta *meta) {
  g_return_if_fail(meta != NULL);
  meta->sections |= GST_DIVER_META_SECTION_GAIT;
  meta->n_gait_candidates = 0;
  memset(&meta->gait_grid, 0, sizeof(meta->gait_grid));
  g_clear_pointer(&meta->gait_scores, g_free);
  g_clear_pointer(&meta->gait_spectrum, g_free);
  meta->n_gait_spectrum = 0;
  meta->gait_spectrum_bin_hz = 0.0;
}

/**
 * gst_diver_meta_set_gait_spectrum:
 * @meta: a #GstDiverMeta
 * @bin_hz: frequency step between bins, Hz (bin k is at k * @bin_hz)
 * @amplitudes: (array length=n_bins) (nullable): amplitude per bin from DC (copied)
 * @n_bins: number of bins
 *
 * Sets the amplitude spectrum of the best-scoring cell (the paper's Fig. 4), for overlays.
 *
 * Since: 0.1
 */
void gst_diver_meta_set_gait_spectrum(GstDiverMeta *meta, gdouble bin_hz, const gfloat *amplitudes,
                                      guint n_bins) {
  g_return_if_fail(meta != NULL);
  meta->sections |= GST_DIVER_META_SECTION_GAIT;
  g_clear_pointer(&meta->gait_spectrum, g_free);
  meta->n_gait_spectrum = 0;
  meta->gait_spectrum_bin_hz = bin_hz;
  if (amplitudes && n_bins > 0) {
    meta->gait_spectrum = g_memdup2(amplitudes, (gsize)n_bins * sizeof(gfloat));
    meta->n_gait_spectrum = n_bins;
  }
}

/**
 * gst_diver_meta_get_gait_spectrum:
 * @meta: a #GstDiverMeta
 * @bin_hz: (out) (optional): frequency step between bins, Hz
 * @n_bins: (out) (optional): number of bins
 *
 * Returns: (transfer none) (array length=n_bins) (nullable): the best cell's amplitude
 *   spectrum, or NULL when none was attached
 *
 * Since: 0.1
 */
const gfloat *gst_diver_meta_get_gait_spectrum(const GstDiverMeta *meta, gdouble *bin_hz,
                                               guint *n_bins) {
  g_return_val_if_fail(meta != NULL, NULL);
  if (bin_hz)
    *bin_hz = meta->gait_spectrum_bin_hz;
  if (n_bins)
    *n_bins = meta->n_gait_spectrum;
  return meta->gait_spectrum;
}

/**
 * gst_diver_meta_add_gait_candidate:
 * @meta: a #GstDiverMeta
 * @candidate: the candidate to append (copied)
 *
 * Appends a candidate; callers add them best first. Marks the gait section present.
 *
 * Returns: FALSE when the section already holds %GST_DIVER_META_MAX_GAIT_CANDIDATES
 *
 * Since: 0.1
 */
gboolean gst_diver_meta_add_gait_candidate(GstDiverMeta *meta,
                                           const GstDiverGaitCandidate *candidate) {
  g_return_val_if_fail(meta != NULL && candidate != NULL, FALSE);
  meta->sections |= GST_DIVER_META_SECTION_GAIT;
  if (meta->n_gait_candidates >= GST_DIVER_META_MAX_GAIT_CANDIDATES)
    return FALSE;
  meta->gait_candidates[meta->n_gait_candidates++] = *candidate;
  return TRUE;
}

/**
 * gst_diver_meta_get_n_gait_candidates:
 * @meta: a #GstDiverMeta
 *
 * Returns: the number of gait candidates, 0 when the section is absent or empty
 *
 * Since: 0.1
 */
guint gst_diver_meta_get_n_gait_candidates(const GstDiverMeta *meta) {
  g_return_val_if_fail(meta != NULL, 0);
  return meta->n_gait_candidates;
}

/**
 * gst_diver_meta_get_gait_candidate:
 * @meta: a #GstDiverMeta
 * @index: 0 for the best candidate
 *
 * Returns: (transfer none) (nullable): the candidate, or NULL when @index is out of range
 *
 * Since: 0.1
 */
const GstDiverGaitCandidate *gst_diver_meta_get_gait_candidate(const GstDiverMeta *meta,
                                                               guint index) {
  g_return_val_if_fail(meta != NULL, NULL);
  return index < meta->n_gait_candidates ? &meta->gait_candidates[index] : NULL;
}

/**
 * gst_diver_meta_set_gait_grid: (skip)
 * @meta: a #GstDiverMeta
 * @grid: the lattice geometry
 * @scores: (array) (nullable): columns x rows scores, row-major (copied), or NULL
 *
 * Sets the whole score grid of the gait section.
 *
 * Skipped by bindings: the length of @scores comes from @grid, which introspection cannot say.
 *
 * Since: 0.1
 */
void gst_diver_meta_set_gait_grid(GstDiverMeta *meta, const GstDiverGaitGrid *grid,
                                  const gfloat *scores) {
  g_return_if_fail(meta != NULL && grid != NULL);
  meta->sections |= GST_DIVER_META_SECTION_GAIT;
  meta->gait_grid = *grid;
  g_clear_pointer(&meta->gait_scores, g_free);
  if (scores && grid->columns > 0 && grid->rows > 0)
    meta->gait_scores = g_memdup2(scores, (gsize)grid->columns * grid->rows * sizeof(gfloat));
}

/**
 * gst_diver_meta_get_gait_grid:
 * @meta: a #GstDiverMeta
 *
 * fouriergait sets the geometry on every meta it writes; the per-cell scores
 * (gst_diver_meta_get_gait_scores()) only with its export-grid property.
 *
 * Returns: (transfer none) (nullable): the lattice geometry, or NULL when no grid was set
 *
 * Since: 0.1
 */
const GstDiverGaitGrid *gst_diver_meta_get_gait_grid(const GstDiverMeta *meta) {
  g_return_val_if_fail(meta != NULL, NULL);
  return meta->gait_grid.columns > 0 ? &meta->gait_grid : NULL;
}

/**
 * gst_diver_meta_get_gait_scores:
 * @meta: a #GstDiverMeta
 * @n_scores: (out) (optional): number of scores
 *
 * Returns: (transfer none) (array length=n_scores) (nullable): the row-major score grid
 *
 * Since: 0.1
 */
const gfloat *gst_diver_meta_get_gait_scores(const GstDiverMeta *meta, guint *n_scores) {
  g_return_val_if_fail(meta != NULL, NULL);
  if (n_scores)
    *n_scores = meta->gait_scores ? meta->gait_grid.columns * meta->gait_grid.rows : 0;
  return meta->gait_scores;
}

/**
 * gst_diver_meta_begin_blobs:
 * @meta: a #GstDiverMeta
 *
 * Marks the blobs section present and empties it.
 *
 * Since: 0.1
 */
void gst_diver_meta_begin_blobs(GstDiverMeta *meta) {
  g_return_if_fail(meta != NULL);
  meta->sections |= GST_DIVER_META_SECTION_BLOBS;
  meta->n_blobs = 0;
  g_clear_pointer(&meta->blob_mask, g_free);
  meta->blob_mask_width = meta->blob_mask_height = meta->blob_mask_stride = 0;
}

/**
 * gst_diver_meta_add_blob:
 * @meta: a #GstDiverMeta
 * @blob: the blob to append (copied)
 *
 * Returns: FALSE when the section already holds %GST_DIVER_META_MAX_BLOBS
 *
 * Since: 0.1
 */
gboolean gst_diver_meta_add_blob(GstDiverMeta *meta, const GstDiverBlob *blob) {
  g_return_val_if_fail(meta != NULL && blob != NULL, FALSE);
  meta->sections |= GST_DIVER_META_SECTION_BLOBS;
  if (meta->n_blobs >= GST_DIVER_META_MAX_BLOBS)
    return FALSE;
  meta->blobs[meta->n_blobs++] = *blob;
  return TRUE;
}

/**
 * gst_diver_meta_get_n_blobs:
 * @meta: a #GstDiverMeta
 *
 * Returns: the number of blobs, 0 when the section is absent or empty
 *
 * Since: 0.1
 */
guint gst_diver_meta_get_n_blobs(const GstDiverMeta *meta) {
  g_return_val_if_fail(meta != NULL, 0);
  return meta->n_blobs;
}

/**
 * gst_diver_meta_get_blob:
 * @meta: a #GstDiverMeta
 * @index: 0 for the best blob
 *
 * Returns: (transfer none) (nullable): the blob, or NULL when @index is out of range
 *
 * Since: 0.1
 */
const GstDiverBlob *gst_diver_meta_get_blob(const GstDiverMeta *meta, guint index) {
  g_return_val_if_fail(meta != NULL, NULL);
  return index < meta->n_blobs ? &meta->blobs[index] : NULL;
}

/**
 * gst_diver_meta_set_blob_mask: (skip)
 * @meta: a #GstDiverMeta
 * @width: mask width in mask pixels
 * @height: mask height in mask pixels
 * @data: (array) (nullable): @stride x @height bytes, 0 = background, non-zero = in the
 *   colour thresholds (copied), or NULL to remove the mask
 * @stride: bytes between mask rows (at least @width)
 *
 * Attaches the colour tracker's debug mask to the blobs section. The mask covers the whole
 * frame at its own resolution (colorblob's is half the frame's in each direction): mask
 * pixel (i, j) covers frame pixels (i * frame_width / width, j * frame_height / height).
 * It is copied with the meta and resampled (nearest neighbour) when the frame is scaled.
 *
 * Skipped by bindings (the length of @data is @stride x @height).
 *
 * Since: 0.1
 */
void gst_diver_meta_set_blob_mask(GstDiverMeta *meta, guint width, guint height, const guint8 *data,
                                  guint stride) {
  guint y;
  g_return_if_fail(meta != NULL);
  g_return_if_fail(data == NULL || (width > 0 && height > 0 && stride >= width));
  meta->sections |= GST_DIVER_META_SECTION_BLOBS;
  g_clear_pointer(&meta->blob_mask, g_free);
  meta->blob_mask_width = meta->blob_mask_height = meta->blob_mask_stride = 0;
  if (!data)
    return;
  /* Stored tightly packed, so copies and scales need not care about the caller's stride. */
  meta->blob_mask = g_malloc((gsize)width * height);
  for (y = 0; y < height; y++)
    memcpy(meta->blob_mask + (gsize)y * width, data + (gsize)y * stride, width);
  meta->blob_mask_width = meta->blob_mask_stride = width;
  meta->blob_mask_height = height;
}

/**
 * gst_diver_meta_get_blob_mask: (skip)
 * @meta: a #GstDiverMeta
 * @width: (out) (optional): mask width
 * @height: (out) (optional): mask height
 * @stride: (out) (optional): bytes between mask rows
 *
 * Bindings get a copy from gst_diver_meta_dup_blob_mask() under this name.
 *
 * Returns: (transfer none) (nullable): the mask set with gst_diver_meta_set_blob_mask(), or
 *   NULL (sizes set to 0) when there is none
 *
 * Since: 0.1
 */
const guint8 *gst_diver_meta_get_blob_mask(const GstDiverMeta *meta, guint *width, guint *height,
                                           guint *stride) {
  g_return_val_if_fail(meta != NULL, NULL);
  if (width)
    *width = meta->blob_mask ? meta->blob_mask_width : 0;
  if (height)
    *height = meta->blob_mask ? meta->blob_mask_height : 0;
  if (stride)
    *stride = meta->blob_mask ? meta->blob_mask_stride : 0;
  return meta->blob_mask;
}

/**
 * gst_diver_meta_dup_blob_mask: (rename-to gst_diver_meta_get_blob_mask)
 * @meta: a #GstDiverMeta
 * @width: (out) (optional): mask width, which is also its stride: the copy is tightly packed
 * @height: (out) (optional): mask height
 *
 * Returns: (transfer full) (nullable): a copy of the blob mask, or NULL (sizes set to 0)
 *   when there is none
 *
 * Since: 0.1
 */
GBytes *gst_diver_meta_dup_blob_mask(const GstDiverMeta *meta, guint *width, guint *height) {
  guint w, h, stride, y;
  const guint8 *mask;
  guint8 *copy;

  g_return_val_if_fail(meta != NULL, NULL);
  mask = gst_diver_meta_get_blob_mask(meta, &w, &h, &stride);
  if (width)
    *width = w;
  if (height)
    *height = h;
  if (!mask)
    return NULL;
  copy = g_malloc((gsize)w * h);
  for (y = 0; y < h; y++)
    memcpy(copy + (gsize)y * w, mask + (gsize)y * stride, w);
  return g_bytes_new_take(copy, (gsize)w * h);
}

/**
 * gst_diver_meta_set_track:
 * @meta: a #GstDiverMeta
 * @track: the followed diver's track (copied)
 *
 * Sets the track section to this one track and marks it present: the followed diver. Further
 * divers' tracks go after it with gst_diver_meta_add_track().
 *
 * Since: 0.1
 */
void gst_diver_meta_set_track(GstDiverMeta *meta, const GstDiverTrack *track) {
  g_return_if_fail(meta != NULL && track != NULL);
  meta->sections |= GST_DIVER_META_SECTION_TRACK;
  meta->tracks[0] = *track;
  meta->n_tracks = 1;
}

/**
 * gst_diver_meta_add_track:
 * @meta: a #GstDiverMeta
 * @track: one more diver's track (copied)
 *
 * Appends a track to the track section and marks it present. The first track, set or added,
 * is the followed diver's, the one gst_diver_meta_get_track() returns.
 *
 * Returns: %FALSE (and nothing added) when the section already holds
 *   %GST_DIVER_META_MAX_TRACKS tracks
 *
 * Since: 0.1
 */
gboolean gst_diver_meta_add_track(GstDiverMeta *meta, const GstDiverTrack *track) {
  g_return_val_if_fail(meta != NULL && track != NULL, FALSE);
  if (!(meta->sections & GST_DIVER_META_SECTION_TRACK))
    meta->n_tracks = 0;
  if (meta->n_tracks >= GST_DIVER_META_MAX_TRACKS)
    return FALSE;
  meta->sections |= GST_DIVER_META_SECTION_TRACK;
  meta->tracks[meta->n_tracks++] = *track;
  return TRUE;
}

/**
 * gst_diver_meta_get_track:
 * @meta: a #GstDiverMeta
 *
 * Returns: (transfer none) (nullable): the followed diver's track (the first), or NULL when
 *   the section is absent
 *
 * Since: 0.1
 */
const GstDiverTrack *gst_diver_meta_get_track(const GstDiverMeta *meta) {
  g_return_val_if_fail(meta != NULL, NULL);
  return (meta->sections & GST_DIVER_META_SECTION_TRACK) && meta->n_tracks > 0 ? &meta->tracks[0]
                                                                               : NULL;
}

/**
 * gst_diver_meta_get_n_tracks:
 * @meta: a #GstDiverMeta
 *
 * Returns: how many divers' tracks the track section holds (0 when it is absent)
 *
 * Since: 0.1
 */
guint gst_diver_meta_get_n_tracks(const GstDiverMeta *meta) {
  g_return_val_if_fail(meta != NULL, 0);
  return (meta->sections & GST_DIVER_META_SECTION_TRACK) ? meta->n_tracks : 0;
}

/**
 * gst_diver_meta_get_nth_track:
 * @meta: a #GstDiverMeta
 * @index: 0 (the followed diver) .. gst_diver_meta_get_n_tracks() - 1
 *
 * Returns: (transfer none) (nullable): that track, or NULL when there is none at @index
 *
 * Since: 0.1
 */
const GstDiverTrack *gst_diver_meta_get_nth_track(const GstDiverMeta *meta, guint index) {
  g_return_val_if_fail(meta != NULL, NULL);
  return index < gst_diver_meta_get_n_tracks(meta) ? &meta->tracks[index] : NULL;
}

/**
 * gst_diver_meta_set_truth:
 * @meta: a #GstDiverMeta
 * @truth: the scene's ground truth (copied)
 *
 * Sets the truth section and marks it present.
 *
 * Since: 0.1
 */
void gst_diver_meta_set_truth(GstDiverMeta *meta, const GstDiverTruth *truth) {
  g_return_if_fail(meta != NULL && truth != NULL);
  meta->sections |= GST_DIVER_META_SECTION_TRUTH;
  meta->truth = *truth;
}

/**
 * gst_diver_meta_get_truth:
 * @meta: a #GstDiverMeta
 *
 * Returns: (transfer none) (nullable): the truth, or NULL when the section is absent
 *
 * Since: 0.1
 */
const GstDiverTruth *gst_diver_meta_get_truth(const GstDiverMeta *meta) {
  g_return_val_if_fail(meta != NULL, NULL);
  return (meta->sections & GST_DIVER_META_SECTION_TRUTH) ? &meta->truth : NULL;
}
