#!/usr/bin/env python3
"""The footage suite (issue 16): the trackers on clips another renderer made.

  footage_eval.py --clip NAME [--footage DIR] --out DIR [--no-assert] [--known-miss T ...]
      runs the pipeline of ../shared/footage/README.md on DIR/NAME.avi, the three modes of
      diverfuse tee'd behind one pair of analysers, each into its own divercontrolsink
      (DIR/NAME.MODE.jsonl), scores them against NAME.truth.jsonl as that README says, writes
      OUT/NAME.json and exits 1 when a target is missed (77 when the clip is absent).
  footage_eval.py --report OUT [--markdown FILE] [--json FILE]
      combines OUT/*.json into one Markdown table and one JSON report.

The clip folder is --footage, else $DIVERTRACK_FOOTAGE, else the meson option footage_dir.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

MODES = ("gait-only", "color-only", "fused")
FUSED_MAX_ERROR = 0.022  # the paper's Table II, the bound the eval suite holds too
FUSED_MIN_RECALL = 0.60
MAX_LOSS_TO_BEST_CUE = 0.01  # fusion may lose at most 1 point to its better cue
EMPTY_MAX_FALSE_RATE = 0.02
# A clip without a fin colour has no diver; a user expecting yellow-finned divers sets yellow.
EMPTY_CLIP_PRESET = "yellow"
SKIP = 77

DEFINITIONS = """\
- **Output**: a frame whose record has a diver state of `tracking`, or `coasting` with a
  valid command: the frames `divercontrolsink` steers on. *Tracking only* counts `tracking`
  frames alone.
- **Successful**: an output whose centre (`cx`, `cy`) lies inside that frame's truth `diver`
  box. **Error rate** = 1 - successful / outputs.
- **Recall** = successful outputs / frames where the diver is visible and kicking, counting
  only frames after the first second.
- **False-output rate** (the diver-free clip): outputs / frames.
"""


def pipeline(clip_path, preset, out_prefix):
    line = (f"filesrc location={clip_path} ! decodebin ! videoconvert ! queue max-size-buffers=8"
            f" ! fouriergait post-messages=false ! colorblob preset={preset} post-messages=false"
            " ! tee name=t")
    for mode in MODES:
        line += (f" t. ! queue max-size-buffers=8 ! diverfuse mode={mode} post-messages=false"
                 f" ! divercontrolsink location={out_prefix}.{mode}.jsonl sync=false"
                 " post-messages=false")
    return line


def load_jsonl(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def inside(box, x, y):
    return box is not None and box[2] > 0 and box[3] > 0 and \
        box[0] <= x < box[0] + box[2] and box[1] <= y < box[1] + box[3]


def ratio(num, den):
    return num / den if den > 0 else math.nan


def score(records, truth, fps):
    """Counts and rates of one mode's records against the truth, with and without coasting."""
    first_second = int(math.ceil(fps))
    c = {"frames": len(truth), "visible": 0, "recall_frames": 0}
    for k in ("", "_tracking"):
        c["outputs" + k] = c["successful" + k] = c["recalled" + k] = 0
    for i, t in enumerate(truth):
        r = records[i]
        visible = bool(t["visible"])
        c["visible"] += visible
        counted_for_recall = visible and bool(t["kicking"]) and i >= first_second
        c["recall_frames"] += counted_for_recall
        d = r.get("diver")
        tracking = r["state"] == "tracking"
        output = tracking or (r["state"] == "coasting" and r["command"]["valid"])
        # As the README scores it: the centre inside the frame's diver box, whether or not the
        # truth calls the diver visible (it does not while the fins are out of view, yet
        # gives the body's box). Scored this way, main at d7c8cd1 gives the figures of issue
        # 16 exactly (lateral: gait-only 26.6%, colour-only 10.1%, fused 4.5%).
        hit = output and d is not None and inside(t["diver"], d["cx"], d["cy"])
        for k, counts in (("", output), ("_tracking", tracking)):
            if counts:
                c["outputs" + k] += 1
                c["successful" + k] += hit
                c["recalled" + k] += hit and counted_for_recall
    rates = {}
    for k in ("", "_tracking"):
        rates["error" + k] = 1.0 - ratio(c["successful" + k], c["outputs" + k]) \
            if c["outputs" + k] else math.nan
        rates["recall" + k] = ratio(c["recalled" + k], c["recall_frames"])
        rates["false_rate" + k] = ratio(c["outputs" + k], c["frames"])
    return c, rates


def targets(has_diver, rates):
    """(name, description, value, limit, pass) for each target of the clip."""
    fused = rates["fused"]
    out = []

    def add(name, desc, value, limit, upper=True):
        ok = not math.isnan(value) and (value <= limit if upper else value >= limit)
        out.append({"name": name, "target": desc, "value": value, "limit": limit, "pass": ok})

    if not has_diver:
        add("false-rate", "fused false-output rate <= 2%", fused["false_rate"],
            EMPTY_MAX_FALSE_RATE)
        return out
    add("error", "fused error <= 2.2%", fused["error"], FUSED_MAX_ERROR)
    add("recall", "fused recall >= 60%", fused["recall"], FUSED_MIN_RECALL, upper=False)
    cues = [rates[m]["error"] for m in ("gait-only", "color-only")
            if not math.isnan(rates[m]["error"])]
    best = min(cues) if cues else math.nan
    add("best-cue", "fused error <= better cue's + 1 point", fused["error"] - best,
        MAX_LOSS_TO_BEST_CUE)
    return out


def pct(v):
    return "n/a" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{100 * v:.1f}%"


def footage_dir(arg):
    return arg or os.environ.get("DIVERTRACK_FOOTAGE") or ""


def run_clip(args):
    folder = footage_dir(args.footage)
    clip = os.path.join(folder, args.clip + ".avi")
    if not folder or not os.path.isfile(clip):
        print(f"SKIP: no clip {clip!r} (set the meson option footage_dir or "
              "DIVERTRACK_FOOTAGE to the folder of ../shared/footage)")
        return SKIP
    with open(os.path.join(folder, args.clip + ".meta.json")) as f:
        meta = json.load(f)
    truth = load_jsonl(os.path.join(folder, args.clip + ".truth.jsonl"))
    preset = meta["fin"] or EMPTY_CLIP_PRESET
    os.makedirs(args.out, exist_ok=True)
    prefix = os.path.join(args.out, args.clip)
    line = pipeline(clip, preset, prefix)
    print("gst-launch-1.0 -q " + line, flush=True)
    t0 = time.monotonic()
    proc = subprocess.run([args.gst_launch, "-q"] + line.split(), stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, timeout=args.timeout)
    wall = time.monotonic() - t0
    if proc.returncode != 0:
        print(proc.stdout)
        print(f"FAIL: the pipeline exited {proc.returncode}")
        return 2
    has_diver = meta["fin"] is not None
    result = {"clip": args.clip, "fin": meta["fin"], "preset": preset, "fps": meta["fps"],
              "width": meta["w"], "height": meta["h"], "frames": len(truth),
              "has_diver": has_diver, "wall_seconds": round(wall, 2), "pipeline": line,
              "modes": {}}
    rates = {}
    for mode in MODES:
        # One record per frame, plus a repeat (failsafe "timeout", the same frame number) each
        # time the stall timeout fired: on a loaded machine a file pipeline can stall that
        # long. The frame's own record is the first with its number.
        by_frame = {}
        repeats = 0
        for r in load_jsonl(f"{prefix}.{mode}.jsonl"):
            if r["frame"] in by_frame:
                repeats += 1
                if r.get("failsafe") != "timeout":
                    print(f"FAIL: {mode} wrote frame {r['frame']} twice, not as a timeout repeat")
                    return 2
            else:
                by_frame[r["frame"]] = r
        if sorted(by_frame) != list(range(len(truth))):
            print(f"FAIL: {mode} wrote records for {len(by_frame)} frames, the truth has "
                  f"{len(truth)}")
            return 2
        if repeats:
            print(f"  note: {mode}: {repeats} stall-timeout repeat records ignored")
        records = [by_frame[i] for i in range(len(truth))]
        counts, rates[mode] = score(records, truth, meta["fps"])
        result["modes"][mode] = {"counts": counts, "rates": rates[mode]}
    result["targets"] = targets(has_diver, rates)
    for t in result["targets"]:
        t["known_miss"] = t["name"] in args.known_miss
    result["pass"] = all(t["pass"] or t["known_miss"] for t in result["targets"])

    print(f"{args.clip}: {len(truth)} frames, {wall:.1f} s wall")
    print(f"  {'mode':<11}{'outputs':>8}{'error':>8}{'recall':>8}{'false':>8}"
          f"  | tracking only:{'outputs':>8}{'error':>8}{'recall':>8}")
    for mode in MODES:
        c, r = result["modes"][mode]["counts"], rates[mode]
        false = "" if has_diver else pct(r['false_rate'])
        print(f"  {mode:<11}{c['outputs']:>8}{pct(r['error']):>8}{pct(r['recall']):>8}"
              f"{false:>8}  |{'':14}{c['outputs_tracking']:>8}"
              f"{pct(r['error_tracking']):>8}{pct(r['recall_tracking']):>8}")
    unexpected = False
    for t in result["targets"]:
        status = "pass" if t["pass"] else "MISSED"
        if t["known_miss"]:
            status += " (known miss)"
            unexpected = unexpected or t["pass"]
        print(f"  target {t['target']:<40} {pct(t['value'])}: {status}")
    with open(prefix + ".json", "w") as f:
        json.dump(result, f, indent=1, allow_nan=True)
    if args.no_assert:
        return 0
    if not result["pass"]:
        print(f"FAIL: {args.clip} misses its targets")
        return 1
    if unexpected:
        print(f"FAIL: {args.clip}: a known miss now meets its target; take it off the "
              "known-miss list in tests/footage/meson.build")
        return 1
    return 0


def report(args):
    results = []
    for name in sorted(os.listdir(args.report)):
        if name.endswith(".json") and name != "report.json":
            with open(os.path.join(args.report, name)) as f:
                r = json.load(f)
            if "clip" in r:
                results.append(r)
    if not results:
        print(f"SKIP: no clip results in {args.report}")
        return SKIP
    md = ["Clips from another renderer (`../shared/footage`), scored as its README says, with "
          "the elements' defaults and the colour preset from the fin colour "
          f"(`{EMPTY_CLIP_PRESET}` on the diver-free clip).", "", DEFINITIONS,
          "| clip | mode | outputs | error | recall | false outputs | tracking only: outputs "
          "| error | recall |",
          "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for r in results:
        for mode in MODES:
            c, rt = r["modes"][mode]["counts"], r["modes"][mode]["rates"]
            false = pct(rt["false_rate"]) if not r["has_diver"] else ""
            error = pct(rt["error"]) if r["has_diver"] else ""
            recall = pct(rt["recall"]) if r["has_diver"] else ""
            t_error = pct(rt["error_tracking"]) if r["has_diver"] else \
                pct(rt["false_rate_tracking"]) + " false"
            t_recall = pct(rt["recall_tracking"]) if r["has_diver"] else ""
            md.append(f"| {r['clip']} | {mode} | {c['outputs']} | {error} | {recall} | {false} "
                      f"| {c['outputs_tracking']} | {t_error} | {t_recall} |")
    md += ["", "Targets (issue 16):", ""]
    for r in results:
        for t in r["targets"]:
            status = "pass" if t["pass"] else "**missed**"
            if t.get("known_miss"):
                status += " (known miss)"
            md.append(f"- {r['clip']}: {t['target']}: {pct(t['value'])}, {status}")
    text = "\n".join(md) + "\n"
    out_md = args.markdown or os.path.join(args.report, "report.md")
    with open(out_md, "w") as f:
        f.write(text)
    with open(args.json or os.path.join(args.report, "report.json"), "w") as f:
        json.dump(results, f, indent=1, allow_nan=True)
    print(text)
    return 0


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--clip")
    p.add_argument("--footage", default="")
    p.add_argument("--out", default="footage-results")
    p.add_argument("--gst-launch", default="gst-launch-1.0")
    p.add_argument("--timeout", type=float, default=600)
    p.add_argument("--no-assert", action="store_true")
    p.add_argument("--known-miss", action="append", default=[],
                   help="a target name (error, recall, best-cue, false-rate) known to be missed")
    p.add_argument("--report")
    p.add_argument("--markdown")
    p.add_argument("--json")
    args = p.parse_args()
    if args.report:
        return report(args)
    if not args.clip:
        p.error("--clip or --report")
    return run_clip(args)


if __name__ == "__main__":
    sys.exit(main())
