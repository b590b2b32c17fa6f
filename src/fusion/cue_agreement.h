// How often gait and colour point at the same place in this stream: the fusion's measure of
// its own reliability. Where a diver kicks in fin-coloured fins, a kick among the strongest
// nearly always lies on a blob of the fin colour (measured: 70-99% of the frames in which
// both cues report something, on every diver scene of divertestsrc and of the public
// footage). Where the two cues see different things (plants and caustics kicking, fish and
// snow of the fin colour, fins that colour cannot see in murk), they meet only by chance
// (9-52%: a diver-free reef, white or blue fins lost in murk), and a blob that happens to
// sit in a kick region is a coincidence, not a diver.
#pragma once

namespace divertrack {

class CueAgreement {
 public:
  // Seconds over which the rate forgets: several kicks, and several passes of a fish.
  static constexpr double kMemory = 10.0;
  // What the rate starts from, and how many seconds of evidence that prior weighs: neutral,
  // outweighed within a second or two of frames with both cues, and always there (against
  // kMemory seconds of evidence at most: a share of 0.9 reads 0.83, one of 0.2 reads 0.25).
  static constexpr double kPriorRate = 0.5, kPriorWeight = 2.0;

  void Reset() { *this = CueAgreement(); }
  // One frame at `time` where both cues reported something; `agree`: they point at the same
  // place (DiverTracker: a kick among the strongest holds a blob).
  void Update(double time, bool agree);
  // 0..1: the share of such frames, recently, where the cues agreed.
  double rate() const;

 private:
  double both_ = 0.0, agreed_ = 0.0;  // seconds of frames, exponentially forgotten
  double last_time_ = 0.0;
  bool started_ = false;
};

}  // namespace divertrack
