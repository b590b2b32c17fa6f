#include "control/track_record.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace divertrack {

// Enough significant digits for pixels to 0.01 and scores to 1e-4, without float noise.
constexpr int kDoublePrecision = 7;

void TrackRecordWriter::Key(const char *key) {
  line_ += '"';
  line_ += key;
  line_ += "\": ";
}

void TrackRecordWriter::Int(int64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  line_.append(buf, r.ptr);
}

void TrackRecordWriter::Uint(uint64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  line_.append(buf, r.ptr);
}

void TrackRecordWriter::Double(double v) {
  if (!std::isfinite(v)) {
    line_ += "null";
    return;
  }
  if (v == 0.0)
    v = 0.0;  // "-0" is valid JSON but surprises readers
  char buf[32];
  const auto r =
      std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, kDoublePrecision);
  line_.append(buf, r.ptr);
}

void TrackRecordWriter::String(const char *s) {
  if (!s) {
    line_ += "null";
    return;
  }
  line_ += '"';
  for (; *s; ++s) {
    const unsigned char c = static_cast<unsigned char>(*s);
    if (c == '"' || c == '\\') {
      line_ += '\\';
      line_ += char(c);
    } else if (c < 0x20) {
      char esc[8];
      std::snprintf(esc, sizeof(esc), "\\u%04x", c);
      line_ += esc;
    } else {
      line_ += char(c);
    }
  }
  line_ += '"';
}

void TrackRecordWriter::Bool(bool v) {
  line_ += v ? "true" : "false";
}

void TrackRecordWriter::PoseObject(const WorldPose &p) {
  line_ += "{";
  Key("x");
  Double(p.x);
  line_ += ", ";
  Key("y");
  Double(p.y);
  line_ += ", ";
  Key("depth");
  Double(p.depth);
  line_ += ", ";
  Key("heading");
  Double(p.heading);
  line_ += "}";
}

void TrackRecordWriter::BoxObject(const Box &b) {
  line_ += "{";
  BoxFields(b);
  line_ += "}";
}

void TrackRecordWriter::BoxFields(const Box &b) {
  Key("x");
  Int(b.x);
  line_ += ", ";
  Key("y");
  Int(b.y);
  line_ += ", ";
  Key("w");
  Int(b.width);
  line_ += ", ";
  Key("h");
  Int(b.height);
}

void FollowDiver(unsigned target_id, DiverFrame *frame) {
  if (target_id == 0 || !frame->has_track)
    return;
  for (const TrackOutput &t : frame->tracks)
    if (t.id == target_id) {
      frame->track = t;
      return;
    }
  frame->track = TrackOutput();  // searching: the chosen diver is not in view
}

void TrackRecordWriter::TrackFields(const TrackOutput &d) {
  line_ += '{';
  Key("state");
  String(TrackStateName(d.state));
  line_ += ", ";
  BoxFields(d.box);
  line_ += ", ";
  Key("cx");
  Double(d.cx);
  line_ += ", ";
  Key("cy");
  Double(d.cy);
  line_ += ", ";
  Key("confidence");
  Double(d.confidence);
  line_ += ", ";
  Key("source");
  String(TrackSourceName(d.source));
  line_ += ", ";
  Key("id");
  Uint(d.id);
  line_ += '}';
}

const std::string &TrackRecordWriter::Write(const TrackRecord &r) {
  line_.clear();
  line_ += '{';
  Key("frame");
  Uint(r.frame);
  line_ += ", ";
  Key("pts");
  if (r.has_pts)
    Uint(r.pts);
  else
    line_ += "null";
  line_ += ", ";
  Key("width");
  Int(r.width);
  line_ += ", ";
  Key("height");
  Int(r.height);
  line_ += ", ";

  const DiverFrame &a = r.analysis;
  Key("diver");
  if (r.has_diver())
    TrackFields(a.track);
  else
    line_ += "null";
  line_ += ", ";
  // When several divers are tracked (DESIGN.md), each with a position worth acting on, in
  // the meta's order; absent with one, so that a one-diver record is DESIGN.md's exactly.
  if (a.tracks.size() > 1) {
    Key("divers");
    line_ += '[';
    bool first = true;
    for (const TrackOutput &t : a.tracks) {
      if (!t.valid())
        continue;
      if (!first)
        line_ += ", ";
      first = false;
      TrackFields(t);
    }
    line_ += "], ";
  }

  Key("gait");
  line_ += '[';
  for (size_t i = 0; i < a.gait.size(); ++i) {
    const GaitCandidate &g = a.gait[i];
    if (i)
      line_ += ", ";
    line_ += '{';
    BoxFields(g.box);
    line_ += ", ";
    Key("score");
    Double(g.score);
    line_ += ", ";
    Key("frequency");
    Double(g.frequency);
    line_ += ", ";
    Key("kind");
    String(GaitKindName(g.kind));
    line_ += '}';
  }
  line_ += "], ";

  Key("blobs");
  line_ += '[';
  for (size_t i = 0; i < a.blobs.size(); ++i) {
    const FrameBlob &b = a.blobs[i];
    if (i)
      line_ += ", ";
    line_ += '{';
    BoxFields(b.box);
    line_ += ", ";
    Key("area");
    Uint(b.area);
    line_ += '}';
  }
  line_ += "], ";

  Key("command");
  line_ += '{';
  Key("yaw");
  Double(r.command.yaw);
  line_ += ", ";
  Key("pitch");
  Double(r.command.pitch);
  line_ += ", ";
  Key("surge");
  Double(r.command.surge);
  line_ += ", ";
  Key("valid");
  Bool(r.command.valid);
  line_ += "}, ";

  Key("state");
  String(r.state());
  line_ += ", ";
  Key("failsafe");
  String(r.failsafe);
  line_ += ", ";
  Key("truth");
  if (a.has_truth) {
    line_ += "{";
    Key("visible");
    Bool(a.truth.visible);
    line_ += ", ";
    Key("kicking");
    Bool(a.truth.kicking);
    line_ += ", ";
    Key("diver");
    BoxObject(a.truth.diver);
    line_ += ", ";
    Key("fins");
    BoxObject(a.truth.fins);
    if (a.truth.has_poses) {
      line_ += ", ";
      Key("vehicle");
      Bool(a.truth.vehicle);
      line_ += ", ";
      Key("camera");
      PoseObject(a.truth.camera);
      line_ += ", ";
      Key("diver_pose");
      PoseObject(a.truth.diver_pose);
      line_ += ", ";
      Key("distance");
      Double(a.truth.distance);
    }
    if (a.truth.has_buddy) {
      line_ += ", ";
      Key("buddy");
      line_ += "{";
      Key("visible");
      Bool(a.truth.buddy_visible);
      line_ += ", ";
      Key("box");
      BoxObject(a.truth.buddy);
      line_ += ", ";
      Key("pose");
      PoseObject(a.truth.buddy_pose);
      line_ += "}";
    }
    line_ += "}";
  } else {
    line_ += "null";
  }
  line_ += "}\n";
  return line_;
}

}  // namespace divertrack
