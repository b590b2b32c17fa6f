// The JSON-lines record: exact field names and order (the design's, and each gait entry's
// kind), nulls, number formatting independent of the locale, and no allocation once the line
// buffer has grown.
#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <limits>
#include <string>

#include "control/track_record.h"

using divertrack::DiverFrame;
using divertrack::FrameBlob;
using divertrack::GaitCandidate;
using divertrack::GaitKind;
using divertrack::TrackRecord;
using divertrack::TrackRecordWriter;
using divertrack::TrackSource;
using divertrack::TrackState;

namespace {

TrackRecord Example() {
  TrackRecord r;
  r.frame = 12;
  r.has_pts = true;
  r.pts = 400000000;
  r.width = 720;
  r.height = 480;
  DiverFrame &a = r.analysis;
  a.has_track = true;
  a.track.state = TrackState::kTracking;
  a.track.box = {300, 180, 90, 70};
  a.track.cx = 345;
  a.track.cy = 215;
  a.track.confidence = 0.93;
  a.track.source = TrackSource::kFused;
  a.track.id = 1;
  a.has_gait = true;
  GaitCandidate g;
  g.box = {270, 180, 180, 120};
  g.score = 0.81;
  g.frequency = 1.4;
  a.gait.push_back(g);
  a.has_blobs = true;
  FrameBlob b;
  b.box = {310, 230, 40, 25};
  b.area = 610;
  a.blobs.push_back(b);
  r.command = {0.12, -0.05, 0.4, true};
  return r;
}

const char *kExample =
    "{\"frame\": 12, \"pts\": 400000000, \"width\": 720, \"height\": 480, "
    "\"diver\": {\"state\": \"tracking\", \"x\": 300, \"y\": 180, \"w\": 90, \"h\": 70, "
    "\"cx\": 345, \"cy\": 215, \"confidence\": 0.93, \"source\": \"fused\", \"id\": 1}, "
    "\"gait\": [{\"x\": 270, \"y\": 180, \"w\": 180, \"h\": 120, \"score\": 0.81, "
    "\"frequency\": 1.4, \"kind\": \"cell\"}], "
    "\"blobs\": [{\"x\": 310, \"y\": 230, \"w\": 40, \"h\": 25, \"area\": 610}], "
    "\"command\": {\"yaw\": 0.12, \"pitch\": -0.05, \"surge\": 0.4, \"valid\": true}, "
    "\"state\": \"tracking\", \"failsafe\": null, \"truth\": null}\n";

}  // namespace

TEST(TrackRecord, TheDesignExampleExactly) {
  TrackRecordWriter w;
  EXPECT_EQ(w.Write(Example()), kExample);
}

TEST(TrackRecord, SeveralDiversAreListedAndTheFollowedOneIsTheDiver) {
  TrackRecord r = Example();
  DiverFrame &a = r.analysis;
  divertrack::TrackOutput lost = a.track, other = a.track;
  lost.state = TrackState::kLost;
  lost.id = 2;
  other.id = 3;
  other.box = {500, 100, 60, 50};
  other.cx = 530;
  other.cy = 125;
  a.tracks = {a.track, lost, other};
  TrackRecordWriter w;
  std::string line = w.Write(r);
  const std::string first =
      "{\"state\": \"tracking\", \"x\": 300, \"y\": 180, \"w\": 90, \"h\": 70, \"cx\": 345, "
      "\"cy\": 215, \"confidence\": 0.93, \"source\": \"fused\", \"id\": 1}";
  const std::string third =
      "{\"state\": \"tracking\", \"x\": 500, \"y\": 100, \"w\": 60, \"h\": 50, \"cx\": 530, "
      "\"cy\": 125, \"confidence\": 0.93, \"source\": \"fused\", \"id\": 3}";
  // The lost diver has no position worth acting on: not listed.
  EXPECT_NE(line.find("\"diver\": " + first + ", \"divers\": [" + first + ", " + third + "], "),
            std::string::npos)
      << line;

  divertrack::FollowDiver(0, &a);  // the tracker's own choice
  EXPECT_EQ(a.track.id, 1u);
  divertrack::FollowDiver(3, &a);
  line = w.Write(r);
  EXPECT_NE(line.find("\"diver\": " + third), std::string::npos) << line;
  divertrack::FollowDiver(7, &a);  // not in view: nobody, never another diver
  line = w.Write(r);
  EXPECT_NE(line.find("\"diver\": null"), std::string::npos) << line;
  EXPECT_NE(line.find("\"state\": \"searching\""), std::string::npos) << line;
}

TEST(TrackRecord, NullsAndEmptyArrays) {
  TrackRecord r;
  r.frame = 3;
  r.width = 320;
  r.height = 240;
  r.failsafe = "timeout";
  TrackRecordWriter w;
  EXPECT_EQ(w.Write(r),
            "{\"frame\": 3, \"pts\": null, \"width\": 320, \"height\": 240, \"diver\": null, "
            "\"gait\": [], \"blobs\": [], "
            "\"command\": {\"yaw\": 0, \"pitch\": 0, \"surge\": 0, \"valid\": false}, "
            "\"state\": null, \"failsafe\": \"timeout\", \"truth\": null}\n");
}

TEST(TrackRecord, StateWithoutADiverWhenTheTrackIsNotValid) {
  for (TrackState state : {TrackState::kSearching, TrackState::kLost}) {
    TrackRecord r = Example();
    r.analysis.track.state = state;
    TrackRecordWriter w;
    const std::string &line = w.Write(r);
    EXPECT_NE(line.find("\"diver\": null"), std::string::npos) << line;
    EXPECT_NE(line.find(std::string("\"state\": \"") + divertrack::TrackStateName(state) + "\""),
              std::string::npos)
        << line;
  }
}

TEST(TrackRecord, ACrossingSwimmersKind) {
  TrackRecord r = Example();
  r.analysis.gait[0].kind = GaitKind::kCrossing;
  TrackRecordWriter w;
  EXPECT_NE(w.Write(r).find("\"frequency\": 1.4, \"kind\": \"crossing\"}"), std::string::npos);
}

TEST(TrackRecord, TruthWhenTheSourceKnewIt) {
  TrackRecord r = Example();
  r.analysis.has_truth = true;
  r.analysis.truth.visible = true;
  r.analysis.truth.kicking = false;
  r.analysis.truth.diver = {280, 160, 120, 200};
  r.analysis.truth.fins = {290, 300, 100, 60};
  TrackRecordWriter w;
  const std::string &line = w.Write(r);
  EXPECT_NE(line.find("\"truth\": {\"visible\": true, \"kicking\": false, \"diver\": {\"x\": 280, "
                      "\"y\": 160, \"w\": 120, \"h\": 200}, \"fins\": {\"x\": 290, \"y\": 300, "
                      "\"w\": 100, \"h\": 60}}}\n"),
            std::string::npos)
      << line;
}

// A source that knows the poses (divertestsrc) and a buddy: they follow the boxes, the poses as
// {x, y, depth, heading}; a source without them writes the truth as above.
TEST(TrackRecord, TruthWithPosesAndABuddy) {
  TrackRecord r = Example();
  r.analysis.has_truth = true;
  r.analysis.truth.visible = true;
  r.analysis.truth.diver = {280, 160, 120, 200};
  r.analysis.truth.has_poses = true;
  r.analysis.truth.vehicle = true;
  r.analysis.truth.camera = {1.5, -2, 12.25, 0.5};
  r.analysis.truth.diver_pose = {2, 1, 13, -0.25};
  r.analysis.truth.distance = 3.5;
  r.analysis.truth.has_buddy = true;
  r.analysis.truth.buddy_visible = false;
  r.analysis.truth.buddy_pose = {3, 0.5, 13.25, 0};
  TrackRecordWriter w;
  const std::string &line = w.Write(r);
  EXPECT_NE(line.find("\"fins\": {\"x\": 0, \"y\": 0, \"w\": 0, \"h\": 0}, \"vehicle\": true, "
                      "\"camera\": {\"x\": 1.5, \"y\": -2, \"depth\": 12.25, \"heading\": 0.5}, "
                      "\"diver_pose\": {\"x\": 2, \"y\": 1, \"depth\": 13, \"heading\": -0.25}, "
                      "\"distance\": 3.5, \"buddy\": {\"visible\": false, \"box\": {\"x\": 0, "
                      "\"y\": 0, \"w\": 0, \"h\": 0}, \"pose\": {\"x\": 3, \"y\": 0.5, "
                      "\"depth\": 13.25, \"heading\": 0}}}}\n"),
            std::string::npos)
      << line;
}

TEST(TrackRecord, NonFiniteNumbersAreNullAndNegativeZeroIsZero) {
  TrackRecord r = Example();
  r.analysis.track.confidence = std::numeric_limits<double>::quiet_NaN();
  r.analysis.track.cx = std::numeric_limits<double>::infinity();
  r.command.yaw = -0.0;
  TrackRecordWriter w;
  const std::string &line = w.Write(r);
  EXPECT_NE(line.find("\"confidence\": null"), std::string::npos);
  EXPECT_NE(line.find("\"cx\": null"), std::string::npos);
  EXPECT_NE(line.find("\"yaw\": 0,"), std::string::npos);
}

TEST(TrackRecord, NumbersIgnoreTheLocale) {
  const char *locales[] = {"de_DE.UTF-8", "de_DE", "fr_FR.UTF-8", "nl_NL.UTF-8"};
  const char *set = nullptr;
  for (const char *l : locales)
    if ((set = std::setlocale(LC_NUMERIC, l)))
      break;
  TrackRecordWriter w;
  const std::string line = w.Write(Example());
  std::setlocale(LC_NUMERIC, "C");
  EXPECT_EQ(line, kExample);
  if (!set)
    GTEST_SKIP() << "no comma-decimal locale installed; checked in the C locale only";
}

TEST(TrackRecord, StringsAreEscaped) {
  TrackRecord r = Example();
  r.failsafe = "a\"b\\c\n";
  TrackRecordWriter w;
  EXPECT_NE(w.Write(r).find("\"failsafe\": \"a\\\"b\\\\c\\u000a\""), std::string::npos);
}

TEST(TrackRecord, NoAllocationOnceWarm) {
  TrackRecord r = Example();
  for (int i = 0; i < 16; ++i)
    r.analysis.gait.push_back(r.analysis.gait.front());
  for (int i = 0; i < 32; ++i)
    r.analysis.blobs.push_back(r.analysis.blobs.front());
  TrackRecordWriter w;
  w.Write(r);
  const char *data = w.line().data();
  const size_t capacity = w.line().capacity();
  for (int i = 0; i < 1000; ++i) {
    r.frame = 1000000000ull + i;
    r.analysis.track.cx = 123.456789 + i;
    w.Write(r);
    ASSERT_EQ(w.line().data(), data);
    ASSERT_EQ(w.line().capacity(), capacity);
  }
}
