#!/usr/bin/python3
"""colorblob's calibrate on a footage clip (docs/elements/colorblob.md, "Signal").

  calibrate_footage.py CLIP PRESET FRAME OUT.jsonl [--footage DIR] [--set NAME=VALUE ...]

Runs filesrc ! decodebin ! videoconvert ! colorblob ! diverfuse mode=color-only !
divercontrolsink, calls `calibrate` with the truth fins' box of frame FRAME (a box that holds
water, as a user's would), and scores the colour-only records as tests/footage/footage_eval.py
does. Not run by the suites: a measurement of the calibration, reported in the docs. Needs
PyGObject and the plugin on GST_PLUGIN_PATH.
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', 'footage'))
import footage_eval  # noqa: E402
import gi  # noqa: E402

gi.require_version('Gst', '1.0')
from gi.repository import Gst  # noqa: E402

BOX_FIELDS = ('hue-min', 'hue-max', 'saturation-min', 'saturation-max', 'value-min', 'value-max')


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('clip')
    ap.add_argument('preset')
    ap.add_argument('frame', type=int)
    ap.add_argument('out')
    ap.add_argument('--set', action='append', default=[], help="another colorblob property")
    ap.add_argument('--footage', default=os.environ.get(
        'DIVERTRACK_FOOTAGE', os.path.join(os.path.dirname(__file__), '..', '..', '..', 'shared',
                                           'footage')))
    a = ap.parse_args()
    Gst.init(None)
    base = os.path.join(a.footage, a.clip)
    truth = footage_eval.load_jsonl(base + '.truth.jsonl')
    with open(base + '.meta.json') as f:
        meta = json.load(f)
    p = Gst.parse_launch(
        f'filesrc location={base}.avi ! decodebin ! videoconvert ! colorblob name=cb '
        f'preset={a.preset} {" ".join(a.set)} post-messages=false ! diverfuse mode=color-only post-messages=false '
        f'! divercontrolsink location={a.out} sync=false post-messages=false')
    cb = p.get_by_name('cb')
    seen = [0]

    def probe(pad, info):
        if seen[0] == a.frame:
            x, y, w, h = truth[a.frame]['fins']
            cb.emit('calibrate', int(x), int(y), int(w), int(h))
        seen[0] += 1
        return Gst.PadProbeReturn.OK

    cb.get_static_pad('sink').add_probe(Gst.PadProbeType.BUFFER, probe)
    learnt = {}
    p.set_state(Gst.State.PLAYING)
    bus = p.get_bus()
    types = Gst.MessageType.EOS | Gst.MessageType.ERROR | Gst.MessageType.ELEMENT
    while True:
        m = bus.timed_pop_filtered(Gst.CLOCK_TIME_NONE, types)
        if m.type == Gst.MessageType.ELEMENT:
            st = m.get_structure()
            if st.get_name() == 'colorblob-calibrated':
                learnt = {k: st.get_value(k) for k in BOX_FIELDS}
            continue
        if m.type == Gst.MessageType.ERROR:
            print(m.parse_error(), file=sys.stderr)
            return 1
        break
    p.set_state(Gst.State.NULL)
    records = footage_eval.load_jsonl(a.out)[:len(truth)]
    counts, rates = footage_eval.score(records, truth, meta['fps'])
    print(f"{a.clip} preset={a.preset} {' '.join(a.set)} calibrated on frame {a.frame}: {learnt}; colour-only "
          f"outputs {counts['outputs']}, error {100 * rates['error']:.1f}%, "
          f"recall {100 * rates['recall']:.1f}%")
    return 0


if __name__ == '__main__':
    sys.exit(main())
