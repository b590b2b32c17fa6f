// How well a closed loop followed its diver (issue 17, item 5), from what every frame's truth
// and track say. Plain C++: the closed_loop tool fills the frames from a pipeline,
// test_loop_score from arrays.
#pragma once

#include <string>
#include <vector>

namespace divertrack_eval {

struct LoopFrame {
  double t = 0.0;             // s
  bool in_view = false;       // the followed diver is in the frame and not behind a rock (truth)
  double ex = 0.0, ey = 0.0;  // the diver's box centre from the frame's, per half frame (truth)
  double size = 0.0;          // sqrt(diver box area / frame area) (truth)
  double distance = 0.0;      // m, the camera to the diver's hips (truth)
  bool followed = false;      // the sink had a track to act on (tracking or coasting)
  unsigned id = 0;            // its id
  bool on_diver = false;      // its centre lies in the truth diver box grown by half its size
  bool on_buddy = false;      // the same for the buddy's box (a scene with two divers)
  int state = 0;              // the followed track's GstDiverTrackState, source, for the
  int source = 0;             // frames CSV
  double track_size = 0.0;    // sqrt(track box area / frame area), for the CSV
  double fins_size = 0.0;     // the same for the truth fins box
  // The cues' evidence (the CSV's diagnosis): how many blobs and gait candidates; whether a
  // fin blob's centroid lies in the truth fins box grown by half its size on each side, and a
  // gait candidate's centre in the diver box grown by a quarter on each side; the best gait
  // score there and elsewhere.
  bool blob_on_fins = false, gait_on_diver = false;
  int blobs = 0, gaits = 0;
  double gait_on_score = 0.0, gait_off_score = 0.0;
  bool command_valid = false;
  double yaw = 0.0, pitch = 0.0, surge = 0.0;
  // World poses (m east, m north, m deep, rad), for the plots.
  double camera_x = 0.0, camera_y = 0.0, diver_x = 0.0, diver_y = 0.0;
  bool has_buddy = false;
  double buddy_x = 0.0, buddy_y = 0.0;
};

struct LoopScore {
  int frames = 0;
  double seconds = 0.0;
  // Fraction of frames with the diver in view: in the frame, not behind a rock, and within 3
  // times the set distance (size >= target_size / 3); the measures below use the same.
  double in_view = 0.0;
  // Over the frames in view: the centring error hypot(ex, ey) (0 centred, 1 at the middle of
  // an edge) and the range error |size - target| / target.
  double centring_median = 0.0, centring_p90 = 0.0;
  double range_median = 0.0, range_p90 = 0.0;
  double distance_median = 0.0, distance_p90 = 0.0;  // m, over the frames in view
  double followed = 0.0;                             // fraction of frames with a track
  // A loss: the track gone for 0.5 s or more after being there. A re-acquisition: the track
  // back on the diver after a loss (a track on anything else is not one); its delay counts
  // from the later of the loss and the diver's latest return to view. Not re-acquired: losses
  // the run ended in.
  int losses = 0, reacquisitions = 0, not_reacquired = 0;
  double reacquire_max = 0.0;  // s
  // An identity switch: the followed id changes without a loss between (however short the gap),
  // or the track stays off the diver for 1 s or more while the diver is in view or while it is
  // on the buddy; one stay off the diver counts once.
  int id_switches = 0;
  // Frames without a track whose command was valid and not neutral (the vehicle should hold).
  int unsafe_commands = 0;
};

LoopScore ScoreLoop(const std::vector<LoopFrame> &frames, double target_size);

// One line of a Markdown table, and its header.
std::string LoopScoreHeader();
std::string LoopScoreRow(const std::string &name, const LoopScore &s);

}  // namespace divertrack_eval
