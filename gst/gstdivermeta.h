/**
 * SECTION:gstdivermeta
 * @title: GstDiverMeta
 * @short_description: what gst-divertrack's elements know about the diver in one video buffer
 *
 * At most one #GstDiverMeta per buffer; each element adds its section in turn (fouriergait:
 * gait, colorblob: blobs, diverfuse: track, divertestsrc: truth). The first writer adds the
 * meta with gst_buffer_add_diver_meta(), later ones find it with
 * gst_buffer_get_or_add_diver_meta(); both need a writable buffer. Readers use
 * gst_buffer_get_diver_meta() and the section accessors.
 *
 * Coordinates are pixels of the buffer the meta is attached to; the meta follows
 * videoconvert and videoscale (COPY and video SCALE transforms).
 *
 * Since: 0.1
 */
#ifndef __GST_DIVER_META_H__
#define __GST_DIVER_META_H__

#include <gst/gst.h>
#include <gst/video/video.h>

#include "gstdivertrack-prelude.h"

G_BEGIN_DECLS

/**
 * GST_DIVER_META_API_TYPE:
 *
 * The #GType of the #GstDiverMeta API.
 *
 * Since: 0.1
 */
#define GST_DIVER_META_API_TYPE (gst_diver_meta_api_get_type())
/**
 * GST_DIVER_META_INFO:
 *
 * The registered #GstMetaInfo of #GstDiverMeta.
 *
 * Since: 0.1
 */
#define GST_DIVER_META_INFO (gst_diver_meta_get_info())

/* Capacities of the fixed sections: a meta never allocates for candidates or blobs. */
/**
 * GST_DIVER_META_MAX_GAIT_CANDIDATES:
 *
 * The most gait candidates a #GstDiverMeta holds.
 *
 * Since: 0.1
 */
#define GST_DIVER_META_MAX_GAIT_CANDIDATES 16
/**
 * GST_DIVER_META_MAX_BLOBS:
 *
 * The most colour blobs a #GstDiverMeta holds.
 *
 * Since: 0.1
 */
#define GST_DIVER_META_MAX_BLOBS 32
/**
 * GST_DIVER_META_MAX_TRACKS:
 *
 * The most diver tracks a #GstDiverMeta holds (one per diver followed, the followed first).
 *
 * Since: 0.1
 */
#define GST_DIVER_META_MAX_TRACKS 8

/**
 * GstDiverMetaSections:
 * @GST_DIVER_META_SECTION_NONE: nothing filled in
 * @GST_DIVER_META_SECTION_GAIT: the Fourier gait tracker ran on this buffer
 * @GST_DIVER_META_SECTION_BLOBS: the colour blob tracker ran on this buffer
 * @GST_DIVER_META_SECTION_TRACK: the fused diver track is set
 * @GST_DIVER_META_SECTION_TRUTH: ground truth from divertestsrc is set
 *
 * Which sections of a #GstDiverMeta hold data. A section that is present but empty (no
 * candidate, no blob) means "looked, found nothing"; an absent one means "not looked".
 *
 * Since: 0.1
 */
typedef enum {
  GST_DIVER_META_SECTION_NONE = 0,
  GST_DIVER_META_SECTION_GAIT = (1 << 0),
  GST_DIVER_META_SECTION_BLOBS = (1 << 1),
  GST_DIVER_META_SECTION_TRACK = (1 << 2),
  GST_DIVER_META_SECTION_TRUTH = (1 << 3),
} GstDiverMetaSections;

/**
 * GstDiverTrackState:
 * @GST_DIVER_TRACK_STATE_SEARCHING: no diver yet, evidence is being gathered
 * @GST_DIVER_TRACK_STATE_TRACKING: the diver is seen in this frame
 * @GST_DIVER_TRACK_STATE_COASTING: no evidence; the position is predicted
 * @GST_DIVER_TRACK_STATE_LOST: coasted too long; the track is no longer valid
 *
 * Since: 0.1
 */
typedef enum {
  GST_DIVER_TRACK_STATE_SEARCHING = 0,
  GST_DIVER_TRACK_STATE_TRACKING = 1,
  GST_DIVER_TRACK_STATE_COASTING = 2,
  GST_DIVER_TRACK_STATE_LOST = 3,
} GstDiverTrackState;

/**
 * GstDiverTrackSource:
 * @GST_DIVER_TRACK_SOURCE_FUSED: gait and colour agreed
 * @GST_DIVER_TRACK_SOURCE_GAIT: gait evidence only
 * @GST_DIVER_TRACK_SOURCE_COLOR: colour evidence only
 *
 * Since: 0.1
 */
typedef enum {
  GST_DIVER_TRACK_SOURCE_FUSED = 0,
  GST_DIVER_TRACK_SOURCE_GAIT = 1,
  GST_DIVER_TRACK_SOURCE_COLOR = 2,
} GstDiverTrackSource;

/**
 * GstDiverGaitKind:
 * @GST_DIVER_GAIT_KIND_CELL: a sampling cell whose mean beats in the kick band
 * @GST_DIVER_GAIT_KIND_CROSSING: the silhouette of a swimmer crossing the view, whose outline
 *   beats in the kick band
 *
 * What a #GstDiverGaitCandidate is.
 *
 * Since: 0.1
 */
typedef enum {
  GST_DIVER_GAIT_KIND_CELL = 0,
  GST_DIVER_GAIT_KIND_CROSSING = 1,
} GstDiverGaitKind;

/**
 * GstDiverGaitCandidate:
 * @box: the candidate region: a cell-sized box centred on the peak, or the silhouette of a
 *   swimmer crossing the view (fouriergait's crossing property); @kind tells which
 * @score: 0..1, kick-band purity x presence x salience (for a crossing swimmer: the outline
 *   beat's power against the rest of its changes, as a presence)
 * @frequency: dominant frequency in the kick band, Hz (for a crossing swimmer the outline's
 *   beat, twice the kick rate of a scissor kick seen side-on)
 * @energy: band power, grey levels squared (A^2/2 for a sinusoid of amplitude A); pixels
 *   squared of outline height for a crossing swimmer
 * @column: grid column of the peak cell
 * @row: grid row of the peak cell (for a crossing swimmer: the cell holding its centre)
 * @kind: a cell's kick or a crossing swimmer's silhouette
 *
 * Since: 0.1
 */
typedef struct {
  GstVideoRectangle box;
  gdouble score;
  gdouble frequency;
  gdouble energy;
  guint column;
  guint row;
  GstDiverGaitKind kind;
} GstDiverGaitCandidate;

/**
 * GstDiverGaitGrid:
 * @columns: cells across
 * @rows: cells down
 * @origin_x: left of the first cell, pixels
 * @origin_y: top of the first cell, pixels
 * @step_x: distance between cell columns, pixels
 * @step_y: distance between cell rows, pixels
 * @cell_width: cell width, pixels
 * @cell_height: cell height, pixels
 *
 * Geometry of the gait tracker's cell lattice, in (fractional) pixels of this buffer.
 *
 * Since: 0.1
 */
typedef struct {
  guint columns;
  guint rows;
  gdouble origin_x;
  gdouble origin_y;
  gdouble step_x;
  gdouble step_y;
  gdouble cell_width;
  gdouble cell_height;
} GstDiverGaitGrid;

/**
 * GstDiverBlob:
 * @box: bounding box
 * @cx: centroid x, pixels
 * @cy: centroid y, pixels
 * @area: pixel count (at this buffer's scale)
 * @r: mean colour, red 0..255
 * @g: mean colour, green
 * @b: mean colour, blue
 *
 * Since: 0.1
 */
typedef struct {
  GstVideoRectangle box;
  gdouble cx;
  gdouble cy;
  guint area;
  guint8 r;
  guint8 g;
  guint8 b;
} GstDiverBlob;

/**
 * GstDiverTrack:
 * @state: the track's state
 * @box: the diver's box
 * @cx: centre x, pixels
 * @cy: centre y, pixels
 * @vx: velocity x, pixels per second
 * @vy: velocity y, pixels per second
 * @confidence: 0..1
 * @source: which evidence supports the track
 * @id: track id, new on each re-acquisition
 *
 * Since: 0.1
 */
typedef struct {
  GstDiverTrackState state;
  GstVideoRectangle box;
  gdouble cx;
  gdouble cy;
  gdouble vx;
  gdouble vy;
  gdouble confidence;
  GstDiverTrackSource source;
  guint id;
} GstDiverTrack;

/**
 * GstDiverWorldPose:
 * @x: metres east of where the first frame's camera was
 * @y: metres north of it (the first frame's camera looks north)
 * @depth: metres below the surface
 * @heading: radians from north towards east
 *
 * Where something is in the world of a synthetic dive.
 *
 * Since: 0.1
 */
typedef struct {
  gdouble x;
  gdouble y;
  gdouble depth;
  gdouble heading;
} GstDiverWorldPose;

/**
 * GstDiverTruth:
 * @diver: the whole diver's box, fins included
 * @fins: the fins' box
 * @kicking: the diver is kicking in this frame
 * @visible: any part of the diver is in the frame (and not behind a rock)
 * @has_poses: @camera, @diver_pose and @distance are set
 * @vehicle: the camera rides a simulated vehicle (divertestsrc vehicle=true)
 * @camera: the camera's pose: the vehicle's, or the fixed camera's
 * @diver_pose: the diver's hips and heading (when the scene has a diver)
 * @distance: metres from the camera to the diver's hips along the camera's heading
 * @has_buddy: the scene has a second diver, the buddy (divertestsrc buddy=true)
 * @buddy_visible: some part of the buddy is in the frame (and not behind a rock)
 * @buddy: the buddy's box, fins included
 * @buddy_pose: the buddy's hips and heading
 *
 * The fields from @has_poses on were appended for the closed loop: a reader built before
 * them sees the same first four, but a writer must be rebuilt (gst_diver_meta_set_truth()
 * copies the whole structure).
 *
 * Since: 0.1
 */
typedef struct {
  GstVideoRectangle diver;
  GstVideoRectangle fins;
  gboolean kicking;
  gboolean visible;
  gboolean has_poses;
  gboolean vehicle;
  GstDiverWorldPose camera;
  GstDiverWorldPose diver_pose;
  gdouble distance;
  gboolean has_buddy;
  gboolean buddy_visible;
  GstVideoRectangle buddy;
  GstDiverWorldPose buddy_pose;
} GstDiverTruth;

/**
 * GstDiverMeta:
 * @meta: parent #GstMeta
 * @sections: which sections hold data
 *
 * Read it with the accessors; the remaining fields are private.
 *
 * Since: 0.1
 */
typedef struct {
  GstMeta meta;
  GstDiverMetaSections sections;

  /*< private >*/
  guint n_gait_candidates;
  GstDiverGaitCandidate gait_candidates[GST_DIVER_META_MAX_GAIT_CANDIDATES];
  GstDiverGaitGrid gait_grid;
  gfloat *gait_scores;   /* columns x rows, row-major, or NULL */
  gfloat *gait_spectrum; /* amplitude per bin from DC, or NULL */
  guint n_gait_spectrum;
  gdouble gait_spectrum_bin_hz;

  guint n_blobs;
  GstDiverBlob blobs[GST_DIVER_META_MAX_BLOBS];
  guint blob_mask_width;
  guint blob_mask_height;
  guint blob_mask_stride;
  guint8 *blob_mask; /* owned; blob_mask_stride x blob_mask_height bytes, or NULL */

  guint n_tracks;
  GstDiverTrack tracks[GST_DIVER_META_MAX_TRACKS]; /* the followed diver's first */
  GstDiverTruth truth;

  gpointer _gst_reserved[GST_PADDING];
} GstDiverMeta;

GST_DIVERTRACK_API GType gst_diver_meta_sections_get_type(void);
GST_DIVERTRACK_API GType gst_diver_track_state_get_type(void);
GST_DIVERTRACK_API GType gst_diver_track_source_get_type(void);
GST_DIVERTRACK_API GType gst_diver_gait_kind_get_type(void);
#define GST_TYPE_DIVER_META_SECTIONS (gst_diver_meta_sections_get_type())
#define GST_TYPE_DIVER_TRACK_STATE (gst_diver_track_state_get_type())
#define GST_TYPE_DIVER_TRACK_SOURCE (gst_diver_track_source_get_type())
#define GST_TYPE_DIVER_GAIT_KIND (gst_diver_gait_kind_get_type())

GST_DIVERTRACK_API GType gst_diver_meta_api_get_type(void);
GST_DIVERTRACK_API const GstMetaInfo *gst_diver_meta_get_info(void);

GST_DIVERTRACK_API GstDiverMeta *gst_buffer_get_diver_meta(GstBuffer *buffer);
GST_DIVERTRACK_API GstDiverMeta *gst_buffer_add_diver_meta(GstBuffer *buffer);
GST_DIVERTRACK_API GstDiverMeta *gst_buffer_get_or_add_diver_meta(GstBuffer *buffer);

GST_DIVERTRACK_API gboolean gst_diver_meta_has_section(const GstDiverMeta *meta,
                                                       GstDiverMetaSections section);

/* gait */
GST_DIVERTRACK_API void gst_diver_meta_begin_gait(GstDiverMeta *meta);
GST_DIVERTRACK_API gboolean
gst_diver_meta_add_gait_candidate(GstDiverMeta *meta, const GstDiverGaitCandidate *candidate);
GST_DIVERTRACK_API guint gst_diver_meta_get_n_gait_candidates(const GstDiverMeta *meta);
GST_DIVERTRACK_API const GstDiverGaitCandidate *gst_diver_meta_get_gait_candidate(
    const GstDiverMeta *meta, guint index);
GST_DIVERTRACK_API void gst_diver_meta_set_gait_grid(GstDiverMeta *meta,
                                                     const GstDiverGaitGrid *grid,
                                                     const gfloat *scores);
GST_DIVERTRACK_API const GstDiverGaitGrid *gst_diver_meta_get_gait_grid(const GstDiverMeta *meta);
GST_DIVERTRACK_API void gst_diver_meta_set_gait_spectrum(GstDiverMeta *meta, gdouble bin_hz,
                                                         const gfloat *amplitudes, guint n_bins);
GST_DIVERTRACK_API const gfloat *gst_diver_meta_get_gait_spectrum(const GstDiverMeta *meta,
                                                                  gdouble *bin_hz, guint *n_bins);
GST_DIVERTRACK_API const gfloat *gst_diver_meta_get_gait_scores(const GstDiverMeta *meta,
                                                                guint *n_scores);

/* blobs */
GST_DIVERTRACK_API void gst_diver_meta_begin_blobs(GstDiverMeta *meta);
GST_DIVERTRACK_API gboolean gst_diver_meta_add_blob(GstDiverMeta *meta, const GstDiverBlob *blob);
GST_DIVERTRACK_API guint gst_diver_meta_get_n_blobs(const GstDiverMeta *meta);
GST_DIVERTRACK_API const GstDiverBlob *gst_diver_meta_get_blob(const GstDiverMeta *meta,
                                                               guint index);
GST_DIVERTRACK_API void gst_diver_meta_set_blob_mask(GstDiverMeta *meta, guint width, guint height,
                                                     const guint8 *data, guint stride);
GST_DIVERTRACK_API const guint8 *gst_diver_meta_get_blob_mask(const GstDiverMeta *meta,
                                                              guint *width, guint *height,
                                                              guint *stride);
GST_DIVERTRACK_API GBytes *gst_diver_meta_dup_blob_mask(const GstDiverMeta *meta, guint *width,
                                                        guint *height);

/* track */
GST_DIVERTRACK_API void gst_diver_meta_set_track(GstDiverMeta *meta, const GstDiverTrack *track);
GST_DIVERTRACK_API const GstDiverTrack *gst_diver_meta_get_track(const GstDiverMeta *meta);
GST_DIVERTRACK_API gboolean gst_diver_meta_add_track(GstDiverMeta *meta,
                                                     const GstDiverTrack *track);
GST_DIVERTRACK_API guint gst_diver_meta_get_n_tracks(const GstDiverMeta *meta);
GST_DIVERTRACK_API const GstDiverTrack *gst_diver_meta_get_nth_track(const GstDiverMeta *meta,
                                                                     guint index);

/* truth */
GST_DIVERTRACK_API void gst_diver_meta_set_truth(GstDiverMeta *meta, const GstDiverTruth *truth);
GST_DIVERTRACK_API const GstDiverTruth *gst_diver_meta_get_truth(const GstDiverMeta *meta);

GST_DIVERTRACK_API const gchar *gst_diver_track_state_get_nick(GstDiverTrackState state);
GST_DIVERTRACK_API const gchar *gst_diver_track_source_get_nick(GstDiverTrackSource source);
GST_DIVERTRACK_API const gchar *gst_diver_gait_kind_get_nick(GstDiverGaitKind kind);

G_END_DECLS

#endif /* __GST_DIVER_META_H__ */
