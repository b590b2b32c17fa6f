// One line of divercontrolsink's JSON-lines output (the DESIGN.md record) and its writer.
#pragma once

#include <cstdint>
#include <string>

#include "common/box.h"
#include "common/diver_frame.h"

namespace divertrack {

struct RecordCommand {
  double yaw = 0.0, pitch = 0.0, surge = 0.0;
  bool valid = false;
};

// What one line carries. Strings are static; the frame's vectors are reused across lines.
struct TrackRecord {
  uint64_t frame = 0;
  bool has_pts = false;
  uint64_t pts = 0;  // nanoseconds
  int width = 0, height = 0;
  // What the buffer's meta said: "diver" (null unless its track is tracking or coasting),
  // "gait" and "blobs" (best first), "state" (null without a track section) and "truth".
  DiverFrame analysis;
  RecordCommand command;
  // Beyond DESIGN.md: why the command is neutral, when it is a failsafe (null, "lost",
  // "timeout").
  const char *failsafe = nullptr;

  bool has_diver() const { return analysis.has_track && analysis.track.valid(); }
  const char *state() const {
    return analysis.has_track ? TrackStateName(analysis.track.state) : nullptr;
  }
};

// Which diver the record (and the controller) follows: with a target id, that diver's track,
// or none (state searching) while it is not in the frame's tracks, so that the vehicle holds
// rather than follow someone else; with 0, the first track, the diver the tracker follows.
void FollowDiver(unsigned target_id, DiverFrame *frame);

// Formats records as single JSON lines ending in '\n', numbers locale-independent
// (std::to_chars), non-finite numbers as null. The line buffer is reused: once it has grown
// to the longest line, writing allocates nothing.
class TrackRecordWriter {
 public:
  TrackRecordWriter() { line_.reserve(4096); }
  const std::string &Write(const TrackRecord &record);
  const std::string &line() const { return line_; }

 private:
  void Key(const char *key);
  void Int(int64_t v);
  void Uint(uint64_t v);
  void Double(double v);
  void String(const char *s);  // nullptr: null
  void Bool(bool v);
  void PoseObject(const WorldPose &p);  // {"x", "y", "depth", "heading"}
  void BoxObject(const Box &b);         // {"x", "y", "w", "h"}
  void BoxFields(const Box &b);         // the same, without the braces
  void TrackFields(const TrackOutput &t);

  std::string line_;
};

}  // namespace divertrack
