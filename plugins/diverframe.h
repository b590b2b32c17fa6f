// The one converter between GstDiverMeta and the core's frame type (src/common/diver_frame.h),
// and the per-frame glue built on it that the elements and the fuzz harness share: every
// element reads and writes the meta through these.
#pragma once

#include <gst/gst.h>

#include <vector>

#include "colour/blob_extractor.h"
#include "common/diver_frame.h"
#include "control/track_record.h"
#include "fusion/evidence.h"
#include "gait/fourier_tracker.h"
#include "gstdivermeta.h"

namespace divertrack {

// Reads every section of `meta` (null: a buffer without one) into `frame`, reusing its
// vectors. The frame's pointers borrow the meta's arrays.
void ReadDiverMeta(const GstDiverMeta *meta, DiverFrame *frame);

// Writers, each replacing one section of a meta the caller may write to
// (gst_buffer_get_or_add_diver_meta()) from the frame's part.
void WriteGaitSection(GstDiverMeta *meta, const DiverFrame &frame);
void WriteBlobSection(GstDiverMeta *meta, const DiverFrame &frame);
void WriteTrack(GstDiverMeta *meta, const TrackOutput &track);
// Appends another diver's track after the followed one; false when the section is full.
bool AddTrack(GstDiverMeta *meta, const TrackOutput &track);
void WriteTruth(GstDiverMeta *meta, const FrameTruth &truth);

// fouriergait's section from its tracker: candidates and grid always, the scores and the
// best cell's spectrum (kept in `spectrum`) on request.
void FillGaitSection(const FourierTracker &tracker, bool with_scores, bool with_spectrum,
                     std::vector<float> *spectrum, DiverFrame *frame);
// colorblob's section from its blobs, with the cleaned mask when given.
void FillBlobSection(const std::vector<Blob> &blobs, const cv::Mat *mask, DiverFrame *frame);

// diverfuse's input: the frame's gait and blob sections in the fusion's terms, in the
// caller's vectors (reused).
FrameEvidence GatherEvidence(const DiverFrame &frame, double time, int width, int height,
                             std::vector<GaitEvidence> *gait, std::vector<BlobEvidence> *blobs);

// divercontrolsink's record of one buffer, all but the command: frame number, PTS, size and
// what its meta says.
void FillRecord(GstBuffer *buffer, uint64_t frame, int width, int height, TrackRecord *record);

}  // namespace divertrack
