#include "diverframe.h"

namespace divertrack {

namespace {

Box ToBox(const GstVideoRectangle &r) {
  return {r.x, r.y, r.w, r.h};
}

GstVideoRectangle ToRectangle(const Box &b) {
  return {b.x, b.y, b.width, b.height};
}

// The C enums hold the same values as the core's; a value no writer of ours sets reads as
// lost (never a position to act on) or as the first source.
TrackState ToTrackState(GstDiverTrackState s) {
  return s >= GST_DIVER_TRACK_STATE_SEARCHING && s <= GST_DIVER_TRACK_STATE_LOST
             ? TrackState(s)
             : TrackState::kLost;
}

TrackSource ToTrackSource(GstDiverTrackSource s) {
  return s >= GST_DIVER_TRACK_SOURCE_FUSED && s <= GST_DIVER_TRACK_SOURCE_COLOR
             ? TrackSource(s)
             : TrackSource::kFused;
}

static_assert(int(TrackState::kLost) == GST_DIVER_TRACK_STATE_LOST &&
                  int(TrackSource::kColor) == GST_DIVER_TRACK_SOURCE_COLOR &&
                  int(GaitKind::kCrossing) == GST_DIVER_GAIT_KIND_CROSSING,
              "the core's enums mirror the meta's");

void ReadGait(const GstDiverMeta *meta, DiverFrame *f) {
  f->has_gait = true;
  for (guint i = 0; i < gst_diver_meta_get_n_gait_candidates(meta); ++i) {
    const GstDiverGaitCandidate *c = gst_diver_meta_get_gait_candidate(meta, i);
    const GaitKind kind =
        c->kind == GST_DIVER_GAIT_KIND_CROSSING ? GaitKind::kCrossing : GaitKind::kCell;
    f->gait.push_back(
        {int(c->column), int(c->row), ToBox(c->box), c->score, c->frequency, c->energy, kind});
  }
  if (const GstDiverGaitGrid *g = gst_diver_meta_get_gait_grid(meta)) {
    f->grid = {int(g->columns), int(g->rows), g->origin_x,   g->origin_y,
               g->step_x,       g->step_y,    g->cell_width, g->cell_height};
    guint n = 0;
    const gfloat *scores = gst_diver_meta_get_gait_scores(meta, &n);
    if (scores && n == g->columns * g->rows)
      f->grid_scores = scores;
  }
  guint bins = 0;
  f->spectrum = gst_diver_meta_get_gait_spectrum(meta, &f->spectrum_bin_hz, &bins);
  f->spectrum_bins = int(bins);
}

void ReadBlobs(const GstDiverMeta *meta, DiverFrame *f) {
  f->has_blobs = true;
  for (guint i = 0; i < gst_diver_meta_get_n_blobs(meta); ++i) {
    const GstDiverBlob *b = gst_diver_meta_get_blob(meta, i);
    f->blobs.push_back({ToBox(b->box), b->cx, b->cy, b->area, b->r, b->g, b->b});
  }
  guint width = 0, height = 0, stride = 0;
  f->mask = gst_diver_meta_get_blob_mask(meta, &width, &height, &stride);
  f->mask_width = int(width);
  f->mask_height = int(height);
  f->mask_stride = long(stride);
}

}  // namespace

void ReadDiverMeta(const GstDiverMeta *meta, DiverFrame *f) {
  f->Clear();
  if (!meta)
    return;
  if (gst_diver_meta_has_section(meta, GST_DIVER_META_SECTION_GAIT))
    ReadGait(meta, f);
  if (gst_diver_meta_has_section(meta, GST_DIVER_META_SECTION_BLOBS))
    ReadBlobs(meta, f);
  const guint tracks = gst_diver_meta_get_n_tracks(meta);
  for (guint i = 0; i < tracks; ++i) {
    const GstDiverTrack *t = gst_diver_meta_get_nth_track(meta, i);
    f->tracks.push_back({ToTrackState(t->state), ToBox(t->box), t->cx, t->cy, t->vx, t->vy,
                         t->confidence, ToTrackSource(t->source), t->id});
  }
  if (tracks > 0) {
    f->has_track = true;
    f->track = f->tracks.front();
  }
  if (const GstDiverTruth *t = gst_diver_meta_get_truth(meta)) {
    f->has_truth = true;
    f->truth.visible = t->visible;
    f->truth.kicking = t->kicking;
    f->truth.diver = ToBox(t->diver);
    f->truth.fins = ToBox(t->fins);
    f->truth.has_poses = t->has_poses;
    f->truth.vehicle = t->vehicle;
    f->truth.camera = {t->camera.x, t->camera.y, t->camera.depth, t->camera.heading};
    f->truth.diver_pose = {t->diver_pose.x, t->diver_pose.y, t->diver_pose.depth,
                           t->diver_pose.heading};
    f->truth.distance = t->distance;
    f->truth.has_buddy = t->has_buddy;
    f->truth.buddy_visible = t->buddy_visible;
    f->truth.buddy = ToBox(t->buddy);
    f->truth.buddy_pose = {t->buddy_pose.x, t->buddy_pose.y, t->buddy_pose.depth,
                           t->buddy_pose.heading};
  }
}

void WriteGaitSection(GstDiverMeta *meta, const DiverFrame &f) {
  gst_diver_meta_begin_gait(meta);
  for (const GaitCandidate &c : f.gait) {
    const GstDiverGaitCandidate gc = {
        ToRectangle(c.box),      c.score, c.frequency, c.energy, guint(c.column), guint(c.row),
        GstDiverGaitKind(c.kind)};
    if (!gst_diver_meta_add_gait_candidate(meta, &gc))
      break;
  }
  const GaitGrid &g = f.grid;
  const GstDiverGaitGrid grid = {guint(g.columns), guint(g.rows), g.origin_x,   g.origin_y,
                                 g.step_x,         g.step_y,      g.cell_width, g.cell_height};
  gst_diver_meta_set_gait_grid(meta, &grid, f.grid_scores);
  if (f.spectrum)
    gst_diver_meta_set_gait_spectrum(meta, f.spectrum_bin_hz, f.spectrum, guint(f.spectrum_bins));
}

void WriteBlobSection(GstDiverMeta *meta, const DiverFrame &f) {
  gst_diver_meta_begin_blobs(meta);
  for (const FrameBlob &b : f.blobs) {
    const GstDiverBlob db = {ToRectangle(b.box), b.cx, b.cy, b.area, b.r, b.g, b.b};
    if (!gst_diver_meta_add_blob(meta, &db))
      break;
  }
  if (f.mask)
    gst_diver_meta_set_blob_mask(meta, guint(f.mask_width), guint(f.mask_height), f.mask,
                                 guint(f.mask_stride));
}

static GstDiverTrack ToTrack(const TrackOutput &o) {
  return {GstDiverTrackState(o.state),
          ToRectangle(o.box),
          o.cx,
          o.cy,
          o.vx,
          o.vy,
          o.confidence,
          GstDiverTrackSource(o.source),
          o.id};
}

void WriteTrack(GstDiverMeta *meta, const TrackOutput &o) {
  const GstDiverTrack t = ToTrack(o);
  gst_diver_meta_set_track(meta, &t);
}

bool AddTrack(GstDiverMeta *meta, const TrackOutput &o) {
  const GstDiverTrack t = ToTrack(o);
  return gst_diver_meta_add_track(meta, &t);
}

void WriteTruth(GstDiverMeta *meta, const FrameTruth &truth) {
  const auto pose = [](const WorldPose &p) {
    return GstDiverWorldPose{p.x, p.y, p.depth, p.heading};
  };
  const GstDiverTruth t = {ToRectangle(truth.diver),
                           ToRectangle(truth.fins),
                           truth.kicking,
                           truth.visible,
                           truth.has_poses,
                           truth.vehicle,
                           pose(truth.camera),
                           pose(truth.diver_pose),
                           truth.distance,
                           truth.has_buddy,
                           truth.buddy_visible,
                           ToRectangle(truth.buddy),
                           pose(truth.buddy_pose)};
  gst_diver_meta_set_truth(meta, &t);
}

void FillGaitSection(const FourierTracker &tracker, bool with_scores, bool with_spectrum,
                     std::vector<float> *spectrum, DiverFrame *f) {
  const GaitResult &result = tracker.cells();
  f->has_gait = true;
  f->gait.assign(tracker.candidates().begin(), tracker.candidates().end());
  // The geometry always, the scores on request.
  const CellGrid &g = tracker.grid();
  f->grid = {
      g.columns(),        g.rows(),           double(g.origin_x()),   double(g.origin_y()),
      double(g.step_x()), double(g.step_y()), double(g.cell_width()), double(g.cell_height())};
  f->grid_scores = with_scores ? result.score.data() : nullptr;
  f->spectrum = nullptr;
  f->spectrum_bins = 0;
  f->spectrum_bin_hz = 0.0;
  if (with_spectrum && result.best_cell >= 0 && result.spectrum_frequency.size() > 1) {
    spectrum->assign(result.best_spectrum.begin(), result.best_spectrum.end());
    f->spectrum = spectrum->data();
    f->spectrum_bins = int(spectrum->size());
    f->spectrum_bin_hz = result.spectrum_frequency[1];
  }
}

void FillBlobSection(const std::vector<Blob> &blobs, const cv::Mat *mask, DiverFrame *f) {
  f->has_blobs = true;
  f->blobs.clear();
  for (const Blob &b : blobs)
    f->blobs.push_back({b.box, b.cx, b.cy, unsigned(b.area), b.r, b.g, b.b});
  f->mask = mask ? mask->data : nullptr;
  f->mask_width = mask ? mask->cols : 0;
  f->mask_height = mask ? mask->rows : 0;
  f->mask_stride = mask ? long(mask->step[0]) : 0;
}

FrameEvidence GatherEvidence(const DiverFrame &frame, double time, int width, int height,
                             std::vector<GaitEvidence> *gait, std::vector<BlobEvidence> *blobs) {
  FrameEvidence e;
  e.time = time;
  e.width = width;
  e.height = height;
  gait->clear();
  blobs->clear();
  e.gait_analysed = frame.has_gait;
  for (const GaitCandidate &c : frame.gait)
    gait->push_back({c.box, c.score, c.kind == GaitKind::kCrossing, c.frequency});
  e.blobs_analysed = frame.has_blobs;
  for (const FrameBlob &b : frame.blobs)
    blobs->push_back({b.box, b.cx, b.cy, double(b.area)});
  e.gait = gait->data();
  e.gait_count = int(gait->size());
  e.blobs = blobs->data();
  e.blob_count = int(blobs->size());
  return e;
}

void FillRecord(GstBuffer *buffer, uint64_t frame, int width, int height, TrackRecord *r) {
  const GstClockTime pts = GST_BUFFER_PTS(buffer);
  r->frame = frame;
  r->has_pts = GST_CLOCK_TIME_IS_VALID(pts);
  r->pts = r->has_pts ? pts : 0;
  r->width = width;
  r->height = height;
  r->failsafe = nullptr;
  ReadDiverMeta(gst_buffer_get_diver_meta(buffer), &r->analysis);
}

}  // namespace divertrack
