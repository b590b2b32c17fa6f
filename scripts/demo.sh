#!/usr/bin/env bash
# The README's demo command: installs what is missing, builds, runs the diver-tracking
# pipeline on an embedded synthetic dive (default) or on INPUT (a video file, a /dev/videoN
# device or an rtsp:// URL), writes an annotated video and the track under out/, and prints
# a summary. It runs the elements that exist so far and says which.
#   scripts/demo.sh --follow [SECONDS]: the closed loop instead (docs/closed-loop.md): the
#   vehicle follows the diver's route for SECONDS (300) with the fused tracker, with the truth
#   as the tracker and with no control; prints the score and writes the plots under out/.
set -euo pipefail
cd "$(dirname "$0")/.."
input="${1:-}"

scripts/install-deps.sh
scripts/build.sh >/dev/null
export GST_PLUGIN_PATH="$PWD/build/plugins${GST_PLUGIN_PATH:+:$GST_PLUGIN_PATH}"
mkdir -p out

if [ "$input" = "--follow" ]; then
  seconds="${2:-300}"
  echo "demo: the closed loop, ${seconds} s of the open-water route, three ways (a few minutes)"
  build/tests/eval/closed_loop --scenario open-water --seed 1 --seconds "$seconds" --out out
  echo "demo: wrote out/closed-loop-open-water-seed1.md, -paths.png and -centring.png"
  exit 0
fi

have() { gst-inspect-1.0 "$1" >/dev/null 2>&1; }

frames=1800  # 60 s at 29.97 fps
if [ -z "$input" ]; then
  if have divertestsrc; then
    source="divertestsrc scenario=open-water num-buffers=$frames"
    what="the embedded divertestsrc open-water dive ($frames frames)"
  else
    source="videotestsrc pattern=ball num-buffers=$frames ! video/x-raw,width=720,height=480,framerate=30000/1001"
    what="videotestsrc (divertestsrc is not built yet: no diver in this scene)"
  fi
elif [[ "$input" == rtsp://* ]]; then
  source="rtspsrc location=$input latency=200 ! decodebin"
  what="RTSP stream $input"
elif [[ "$input" == /dev/video* ]]; then
  source="v4l2src device=$input num-buffers=$frames"
  what="camera $input ($frames frames)"
elif [ -f "$input" ]; then
  source="filesrc location=$(printf %q "$input") ! decodebin"
  what="file $input"
else
  echo "demo: '$input' is neither a file, a /dev/video device nor an rtsp:// URL" >&2
  exit 2
fi

chain="videoconvert ! fouriergait"
ran="fouriergait"
for e in colorblob diverfuse; do
  if have "$e"; then chain="$chain ! $e"; ran="$ran, $e"; fi
done
video_branch="videoconvert ! vp8enc deadline=1 cpu-used=4 target-bitrate=4000000 keyframe-max-dist=60 ! webmmux ! filesink location=out/demo.webm"
if have diveroverlay; then video_branch="diveroverlay ! $video_branch"; ran="$ran, diveroverlay"; fi
track_branch="fakesink sync=false"
if have divercontrolsink; then
  track_branch="divercontrolsink location=out/track.jsonl"
  ran="$ran, divercontrolsink"
fi

pipeline="$source ! $chain ! tee name=t t. ! queue ! $video_branch t. ! queue ! $track_branch"
echo "demo: input: $what"
echo "demo: elements: $ran"
echo "demo: gst-launch-1.0 $pipeline"
# -m prints every bus message: the gait messages are counted from it below.
gst-launch-1.0 -m -e $pipeline > out/demo-messages.log 2>&1 || {
  echo "demo: the pipeline failed; see out/demo-messages.log" >&2
  tail -n 20 out/demo-messages.log >&2
  exit 1
}

analysed=$(grep -c '(element): fouriergait,' out/demo-messages.log || true)
echo "demo: wrote out/demo.webm$( [ -f out/track.jsonl ] && echo ' and out/track.jsonl')"
echo "demo: gait analyses: $analysed frames"
if [ -f out/track.jsonl ]; then
  python3 scripts/score-track.py out/track.jsonl | sed 's/^/demo: /'
fi
