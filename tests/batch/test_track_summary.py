"""scripts/batch/track_summary.py on hand-made records: presence counts only 'tracking',
the frame interval comes from the caps' rate before the timestamps, stretches merge across
short gaps, the best frame is the most confident with the track's last 2 s, and a clip with
no diver shows its middle frame."""

import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "batch"))
import track_summary  # noqa: E402

FRAME_NS = 40_000_000  # 25 frames/s


def record(i, state=None, confidence=0.5, cx=100.0, track_id=1, pts=True):
    diver = None
    if state:
        diver = {"state": state, "x": cx - 10, "y": 50, "w": 20, "h": 20, "cx": cx, "cy": 60,
                 "confidence": confidence, "source": "fused", "id": track_id}
    return {"frame": i, "pts": i * FRAME_NS if pts else None, "width": 320, "height": 240,
            "diver": diver, "gait": [], "blobs": []}


class SummaryTest(unittest.TestCase):
    def test_presence_counts_tracking_only(self):
        records = [record(i, "tracking" if i < 50 else "coasting" if i < 75 else None) for i in range(100)]
        s = track_summary.summarise(records)
        self.assertEqual(s["frames"], 100)
        self.assertEqual(s["diver_frames"], 50)
        self.assertAlmostEqual(s["diver_seconds"], 2.0)
        self.assertAlmostEqual(s["duration_s"], 4.0)
        self.assertEqual(s["tracks"], 1)
        self.assertAlmostEqual(s["frame_rate"], 25.0)
        self.assertEqual(len(s["timeline"]), track_summary.TIMELINE_BINS)
        self.assertEqual(s["timeline"][0], 1.0)
        self.assertEqual(s["timeline"][-1], 0.0)

    def test_caps_rate_wins_over_rounded_timestamps(self):
        # WebM keeps milliseconds: 33, 34, 33 ms... The median spacing is 33 ms (30.3/s).
        records = [record(i) for i in range(90)]
        for i, r in enumerate(records):
            r["pts"] = (i * 1000 // 30) * 1_000_000
        self.assertAlmostEqual(track_summary.summarise(records)["frame_rate"], 30.303, places=2)
        self.assertAlmostEqual(track_summary.summarise(records, fps=30.0)["frame_rate"], 30.0)
        self.assertAlmostEqual(track_summary.summarise(records, fps=30.0)["duration_s"], 3.0, places=2)

    def test_segments_merge_short_gaps_and_say_where(self):
        states = ["tracking"] * 25 + [None] * 10 + ["tracking"] * 25 + [None] * 50 + ["tracking"] * 10
        records = [record(i, s, cx=40.0) for i, s in enumerate(states)]
        segments = track_summary.summarise(records)["segments"]
        self.assertEqual(len(segments), 2)  # a 0.4 s gap merges, a 2 s one does not
        self.assertAlmostEqual(segments[0]["start_s"], 0.0)
        self.assertAlmostEqual(segments[0]["end_s"], 2.4)
        self.assertAlmostEqual(segments[0]["x"], 0.125)
        self.assertAlmostEqual(segments[1]["start_s"], 4.4)

    def test_best_frame_and_trail(self):
        records = [record(i, "tracking", confidence=0.4 + (0.5 if i == 80 else 0.0), cx=float(i)) for i in range(100)]
        records.append(record(100, "tracking", confidence=0.99, track_id=2, cx=5.0))
        records[100]["diver"]["state"] = "coasting"  # not present: cannot be the best
        best = track_summary.summarise(records)["best"]
        self.assertEqual(best["frame"], 80)
        self.assertEqual(best["pts"], 80 * FRAME_NS)
        self.assertAlmostEqual(best["confidence"], 0.9)
        self.assertEqual(best["box"], [70.0, 50, 20, 20])
        # 2 s at 25 frames/s before frame 80: frames 30..80.
        self.assertEqual(best["trail"][0], [30.0, 60])
        self.assertEqual(best["trail"][-1], [80.0, 60])
        self.assertEqual(len(best["trail"]), 51)

    def test_several_divers(self):
        records = [record(i) for i in range(10)]
        for r in records:
            r["divers"] = [dict(record(0, "tracking", track_id=1)["diver"]),
                           dict(record(0, "tracking", track_id=4, confidence=0.8)["diver"])]
        s = track_summary.summarise(records)
        self.assertEqual(s["tracks"], 2)
        self.assertEqual(s["track_ids"], [1, 4])
        self.assertAlmostEqual(s["mean_confidence"], 0.8)

    def test_no_diver_shows_the_middle_frame(self):
        s = track_summary.summarise([record(i) for i in range(30)])
        self.assertEqual(s["diver_frames"], 0)
        self.assertIsNone(s["mean_confidence"])
        self.assertEqual(s["best"]["frame"], 15)
        self.assertIsNone(s["best"]["confidence"])

    def test_records_without_timestamps(self):
        s = track_summary.summarise([record(i, "tracking", pts=False) for i in range(50)], fps=25.0)
        self.assertAlmostEqual(s["duration_s"], 2.0)
        self.assertAlmostEqual(s["diver_seconds"], 2.0)

    def test_a_cut_line_is_counted_not_fatal(self):
        path = os.path.join(os.environ.get("TMPDIR", "/tmp"), f"track-summary-{os.getpid()}.jsonl")
        with open(path, "w") as f:
            f.write('{"frame": 0, "pts": 0}\n{"frame": 1, "pts": 4\n[1, 2]\n\n')
        try:
            records, bad = track_summary.read_records(path)
        finally:
            os.remove(path)
        self.assertEqual(len(records), 1)
        self.assertEqual(bad, 2)


if __name__ == "__main__":
    unittest.main()
