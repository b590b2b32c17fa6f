#include "loop_score.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace divertrack_eval {

namespace {
constexpr double kLossSeconds = 0.5;
constexpr double kOffDiverSeconds = 1.0;
constexpr double kFarthestMultiple = 3.0;  // of the set distance: in view no farther

double Quantile(std::vector<double> v, double q) {
  if (v.empty())
    return 0.0;
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, size_t(std::floor(q * double(v.size() - 1) + 0.5)));
  return v[i];
}
}  // namespace

LoopScore ScoreLoop(const std::vector<LoopFrame> &frames, double target_size) {
  LoopScore s;
  s.frames = int(frames.size());
  if (frames.empty())
    return s;
  const double dt =
      frames.size() > 1 ? (frames.back().t - frames.front().t) / (frames.size() - 1) : 1.0 / 30.0;
  s.seconds = frames.size() * dt;
  std::vector<double> centring, range, distance;
  int in_view = 0, followed = 0;
  const int loss_frames = std::max(1, int(std::lround(kLossSeconds / dt)));
  const int off_frames = std::max(1, int(std::lround(kOffDiverSeconds / dt)));

  bool had_track = false;      // a track was followed at some point
  int gap = 0;                 // frames since the track went
  bool lost = false;           // a loss is open
  double loss_time = 0.0;      // when the open loss began
  double back_in_view = -1.0;  // during a loss: since when the diver is in view (-1: not now)
  unsigned last_id = 0;
  int off_run = 0;           // consecutive frames followed off the diver (in view or on the buddy)
  bool off_counted = false;  // this stay off the diver is already an identity switch
  // In view: in the frame, not behind a rock, and near enough to be followed: within three
  // times the set distance (a diver farther off is a speck, in the frame but not followed).
  const double min_size = target_size / kFarthestMultiple;
  auto in_view_at = [&](size_t i) { return frames[i].in_view && frames[i].size >= min_size; };
  for (size_t i = 0; i < frames.size(); ++i) {
    LoopFrame f = frames[i];
    f.in_view = in_view_at(i);
    if (f.in_view) {
      ++in_view;
      centring.push_back(std::hypot(f.ex, f.ey));
      range.push_back(std::fabs(f.size - target_size) / target_size);
      distance.push_back(f.distance);
    }
    if (lost) {  // the diver's latest return to view counts, not an earlier glimpse
      if (!f.in_view)
        back_in_view = -1.0;
      else if (back_in_view < 0.0)
        back_in_view = f.t;
    }
    if (!f.followed) {
      if (f.command_valid && (f.yaw != 0.0 || f.pitch != 0.0 || f.surge != 0.0))
        ++s.unsafe_commands;
      off_run = 0;
      if (had_track && !lost && ++gap == loss_frames) {
        lost = true;
        ++s.losses;
        const size_t first = i + 1 - size_t(loss_frames);
        loss_time = frames[first].t;
        back_in_view = -1.0;
        for (size_t k = i + 1; k-- > first && in_view_at(k);)
          back_in_view = frames[k].t;
      }
      continue;
    }
    ++followed;
    if (lost) {
      if (f.on_diver) {  // back on the diver: re-acquired (a track on anything else is not)
        ++s.reacquisitions;
        const double from = std::max(loss_time, back_in_view >= 0.0 ? back_in_view : f.t);
        s.reacquire_max = std::max(s.reacquire_max, f.t - from);
        lost = false;
      }
    } else if (had_track && f.id != last_id) {
      ++s.id_switches;  // another id without a loss between, however short the gap
      off_counted = true;
    }
    gap = 0;
    had_track = true;
    last_id = f.id;
    if (!f.on_diver && (f.in_view || f.on_buddy)) {
      if (++off_run == off_frames && !off_counted) {
        ++s.id_switches;
        off_counted = true;
      }
    } else {
      off_run = 0;
      if (f.on_diver)
        off_counted = false;
    }
  }
  if (lost)
    ++s.not_reacquired;
  s.in_view = double(in_view) / frames.size();
  s.followed = double(followed) / frames.size();
  s.centring_median = Quantile(centring, 0.5);
  s.centring_p90 = Quantile(centring, 0.9);
  s.range_median = Quantile(range, 0.5);
  s.range_p90 = Quantile(range, 0.9);
  s.distance_median = Quantile(distance, 0.5);
  s.distance_p90 = Quantile(distance, 0.9);
  return s;
}

std::string LoopScoreHeader() {
  return "| run | s | in view | followed | centring median / p90 | range error median / p90 | "
         "distance median / p90 (m) | losses | re-acquired (max s) | not re-acquired | id switches "
         "| unsafe commands |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
}

std::string LoopScoreRow(const std::string &name, const LoopScore &s) {
  char line[512];
  std::snprintf(
      line, sizeof line,
      "| %s | %.0f | %.1f%% | %.1f%% | %.3f / %.3f | %.2f / %.2f | %.2f / %.2f | %d | %d (%.1f) | "
      "%d | %d | %d |\n",
      name.c_str(), s.seconds, 100.0 * s.in_view, 100.0 * s.followed, s.centring_median,
      s.centring_p90, s.range_median, s.range_p90, s.distance_median, s.distance_p90, s.losses,
      s.reacquisitions, s.reacquire_max, s.not_reacquired, s.id_switches, s.unsafe_commands);
  return line;
}

}  // namespace divertrack_eval
