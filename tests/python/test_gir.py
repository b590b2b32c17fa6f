#!/usr/bin/env python3
"""The GstDivertrack-1.0 typelib from Python: every section the elements attach is readable,
with the sizes the C API gives (grid scores columns x rows, mask width x height bytes, the
spectrum's bins), and boxes are where the C side put them (checked against the truth)."""
import unittest

import gi

gi.require_version("Gst", "1.0")
gi.require_version("GstApp", "1.0")
gi.require_version("GstDivertrack", "1.0")
from gi.repository import Gst, GstApp, GstDivertrack  # noqa: E402,F401

WIDTH, HEIGHT, FRAMES = 320, 240, 45


def overlap(a, b):
    w = min(a.x + a.w, b.x + b.w) - max(a.x, b.x)
    h = min(a.y + a.h, b.y + b.h) - max(a.y, b.y)
    return max(w, 0) * max(h, 0)


class TypelibTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        Gst.init(None)
        pipeline = Gst.parse_launch(
            "divertestsrc num-buffers=%d ! video/x-raw,width=%d,height=%d,framerate=30/1 "
            "! fouriergait export-grid=true export-spectrum=true ! colorblob export-mask=true "
            "! diverfuse ! appsink name=sink sync=false" % (FRAMES, WIDTH, HEIGHT))
        sink = pipeline.get_by_name("sink")
        pipeline.set_state(Gst.State.PLAYING)
        cls.samples = []
        while True:
            sample = sink.try_pull_sample(Gst.CLOCK_TIME_NONE)
            if sample is None:
                break
            cls.samples.append(sample)
        pipeline.set_state(Gst.State.NULL)

    def metas(self):
        return [GstDivertrack.buffer_get_diver_meta(s.get_buffer()) for s in self.samples]

    def test_every_buffer_has_all_sections(self):
        self.assertEqual(len(self.samples), FRAMES)
        every = (GstDivertrack.DiverMetaSections.BLOBS | GstDivertrack.DiverMetaSections.TRACK
                 | GstDivertrack.DiverMetaSections.TRUTH)
        for meta in self.metas():
            self.assertIsNotNone(meta)
            self.assertTrue(meta.has_section(every))

    def test_buffer_without_meta_gives_none(self):
        self.assertIsNone(GstDivertrack.buffer_get_diver_meta(Gst.Buffer.new_allocate(None, 16)))

    def test_control_event_round_trip(self):
        event = GstDivertrack.diver_control_event_new(0.25, -0.5, 0.75, True, 40 * Gst.MSECOND)
        self.assertEqual(event.type, Gst.EventType.CUSTOM_UPSTREAM)
        self.assertEqual(event.get_structure().get_name(), "diver-control")
        ok, yaw, pitch, surge, valid, pts = GstDivertrack.diver_control_event_parse(event)
        self.assertTrue(ok)
        self.assertEqual((yaw, pitch, surge, valid, pts), (0.25, -0.5, 0.75, True, 40 * Gst.MSECOND))
        other = Gst.Event.new_custom(Gst.EventType.CUSTOM_UPSTREAM, Gst.Structure.new_empty("x"))
        self.assertFalse(GstDivertrack.diver_control_event_parse(other)[0])

    def test_gait_grid_and_spectrum(self):
        meta = self.metas()[-1]
        self.assertTrue(meta.has_section(GstDivertrack.DiverMetaSections.GAIT))
        grid = meta.get_gait_grid()
        self.assertIsNotNone(grid)
        scores = meta.get_gait_scores()
        self.assertEqual(len(scores), grid.columns * grid.rows)
        self.assertTrue(all(0.0 <= s <= 1.0 for s in scores))
        self.assertLessEqual(grid.origin_x + (grid.columns - 1) * grid.step_x + grid.cell_width,
                             WIDTH + 1)
        amplitudes, bin_hz = meta.get_gait_spectrum()
        self.assertGreater(len(amplitudes), 1)
        self.assertGreater(bin_hz, 0.0)
        best = meta.get_gait_candidate(0)
        self.assertIsNotNone(best)
        self.assertIsNone(meta.get_gait_candidate(meta.get_n_gait_candidates()))
        self.assertGreater(best.frequency, 0.0)
        self.assertLess(best.frequency, bin_hz * len(amplitudes))
        # The default scene's diver kicks facing the camera: the cells find it.
        self.assertEqual(best.kind, GstDivertrack.DiverGaitKind.CELL)
        self.assertEqual(GstDivertrack.diver_gait_kind_get_nick(best.kind), "cell")
        self.assertEqual(
            GstDivertrack.diver_gait_kind_get_nick(GstDivertrack.DiverGaitKind.CROSSING),
            "crossing")

    def test_blob_mask_copy(self):
        mask, width, height = self.metas()[-1].get_blob_mask()
        self.assertGreater(width, 0)
        self.assertGreater(height, 0)
        self.assertEqual(mask.get_size(), width * height)
        self.assertTrue(any(mask.get_data()), "the fins are in the mask")

    def test_blobs_and_track_on_the_diver(self):
        tracked = 0
        for meta in self.metas():
            truth = meta.get_truth()
            for i in range(meta.get_n_blobs()):
                blob = meta.get_blob(i)
                self.assertGreater(blob.area, 0)
                self.assertTrue(blob.box.x <= blob.cx <= blob.box.x + blob.box.w)
            track = meta.get_track()
            if track.state == GstDivertrack.DiverTrackState.TRACKING:
                tracked += 1
                self.assertGreater(overlap(track.box, truth.diver), 0)
                self.assertEqual(GstDivertrack.diver_track_state_get_nick(track.state), "tracking")
        self.assertGreater(tracked, 0)


if __name__ == "__main__":
    unittest.main(verbosity=2)
