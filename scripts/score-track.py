#!/usr/bin/env python3
"""Scores a divercontrolsink JSON-lines track against the ground truth it carries
(divertestsrc's "truth" field), the way the paper's Tables I and II do.

An output is a record whose diver is "tracking"; it is successful when the diver centre lies
inside the truth diver box (fins included). The paper's protocol takes one output every 15
frames; "every frame" counts them all. Prints a summary; exit 0 unless the file is unusable.
"""
import json
import sys


def inside(box, x, y):
    return box["x"] <= x < box["x"] + box["w"] and box["y"] <= y < box["y"] + box["h"]


def main(path):
    records = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            r = json.loads(line)
            if r.get("failsafe") == "timeout":
                continue  # a failsafe line has no frame behind it
            records.append(r)
    if not records:
        print("score: no records in", path)
        return 1
    with_truth = [r for r in records if r.get("truth") is not None]
    outputs = [r for r in with_truth if r["diver"] and r["diver"]["state"] == "tracking"]
    ok = [r for r in outputs
          if r["truth"]["visible"] and inside(r["truth"]["diver"], r["diver"]["cx"], r["diver"]["cy"])]
    paper = [r for r in outputs if r["frame"] % 15 == 14]
    paper_ok = [r for r in ok if r["frame"] % 15 == 14]
    kicking = [r for r in with_truth if r["truth"]["visible"] and r["truth"]["kicking"]]
    recalled = [r for r in kicking if r["diver"] and r["diver"]["state"] == "tracking"]
    print(f"frames: {len(records)}, tracker outputs: {len(outputs)}, successful: {len(ok)}")
    if not with_truth:
        print("no ground truth in the track (not a divertestsrc scene): no error rate")
        return 0

    def rate(bad, n):
        return f"{100.0 * bad / n:.1f}%" if n else "n/a"

    print(f"error rate (every frame): {rate(len(outputs) - len(ok), len(outputs))}")
    print(f"paper protocol (one output per 15 frames): {len(paper)} outputs, "
          f"{len(paper_ok)} successful, error rate {rate(len(paper) - len(paper_ok), len(paper))}"
          " (paper: 20% gait alone, 2.2% with colour)")
    print(f"recall (kicking-diver frames with an output): {rate(len(recalled), len(kicking))}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "out/track.jsonl"))
