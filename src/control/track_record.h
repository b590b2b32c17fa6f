// One line of divercontrolsink's JSON-lines output (the DESIGN.md record) and its writer.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace divertrack {

struct RecordBox {
  int x = 0, y = 0, w = 0, h = 0;
};

struct RecordDiver {
  const char *state = "tracking";  // searching | tracking | coasting | lost
  RecordBox box;
  double cx = 0.0, cy = 0.0;
  double confidence = 0.0;
  const char *source = "fused";  // fused | gait | color
  unsigned id = 0;
};

struct RecordGait {
  RecordBox box;
  double score = 0.0;
  double frequency = 0.0;
};

struct RecordBlob {
  RecordBox box;
  unsigned area = 0;
};

// Ground truth, when the source knew it (divertestsrc).
struct RecordTruth {
  bool visible = false, kicking = false;
  RecordBox diver, fins;
};

struct RecordCommand {
  double yaw = 0.0, pitch = 0.0, surge = 0.0;
  bool valid = false;
};

// What one line carries. Strings are static (enum nicks); vectors are reused across lines.
struct TrackRecord {
  uint64_t frame = 0;
  bool has_pts = false;
  uint64_t pts = 0;  // nanoseconds
  int width = 0, height = 0;
  bool has_diver = false;  // false: "diver": null
  RecordDiver diver;
  std::vector<RecordGait> gait;   // best first
  std::vector<RecordBlob> blobs;  // best first
  RecordCommand command;
  // Beyond DESIGN.md: the track state (null without a track section) and why the command is
  // neutral, when it is a failsafe (null, "lost", "timeout").
  const char *state = nullptr;
  const char *failsafe = nullptr;
  bool has_truth = false;  // false: "truth": null
  RecordTruth truth;
};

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
  void Box(const RecordBox &b);

  std::string line_;
};

}  // namespace divertrack
