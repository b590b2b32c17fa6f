"""The batch's summary.csv and report.html, from the plan and each file's summary.json or
failed.json. The page uses no network resource: thumbnails are relative files, the track
and the presence strip inline SVG, the styles inline."""

import csv
import html
import io
import os
import time

import batch_files

CSV_FIELDS = [
    "path", "status", "frames", "width", "height", "frame_rate", "duration_s", "diver_seconds",
    "diver_fraction", "tracks", "mean_confidence", "best_time_s", "analysis_fps", "warnings",
    "error", "track", "summary", "thumbnail", "annotated",
]


def collect(out, plan):
    """One row per planned file: its summary when done (and still the same file), else its
    failure, else 'missing' (not analysed yet: an interrupted batch, a Slurm array running)."""
    rows = []
    for entry in plan["files"]:
        d = os.path.join(out, entry["dir"])
        summary = batch_files.read_json(os.path.join(d, "summary.json"))
        if batch_files.summary_is_current(entry, summary):
            rows.append({"entry": entry, "status": "ok", "summary": summary})
            continue
        failure = batch_files.read_json(os.path.join(d, "failed.json"))
        if batch_files.failure_is_current(entry, failure):
            rows.append({"entry": entry, "status": "failed", "error": failure.get("error", "")})
        else:
            rows.append({"entry": entry, "status": "missing", "error": "not analysed yet"})
    return rows


def _csv_row(row):
    e, s = row["entry"], row.get("summary") or {}
    rel = lambda name: os.path.join(e["dir"], name) if name else ""  # noqa: E731
    outputs = s.get("outputs", {})
    best = s.get("best") or {}
    return {
        "path": batch_files.display(e["path"]), "status": row["status"], "frames": s.get("frames", ""),
        "width": s.get("width", ""), "height": s.get("height", ""),
        "frame_rate": s.get("frame_rate", ""), "duration_s": s.get("duration_s", ""),
        "diver_seconds": s.get("diver_seconds", ""), "diver_fraction": s.get("diver_fraction", ""),
        "tracks": s.get("tracks", ""),
        "mean_confidence": "" if s.get("mean_confidence") is None else s.get("mean_confidence"),
        "best_time_s": best.get("time_s", "") if best.get("confidence") is not None else "",
        "analysis_fps": s.get("analysis_fps", ""), "warnings": len(s.get("warnings", [])) if s else "",
        "error": row.get("error", ""),
        "track": rel(outputs.get("track")), "summary": rel("summary.json") if s else "",
        "thumbnail": rel(outputs.get("thumbnail")), "annotated": rel(outputs.get("annotated")),
    }


def totals_of(rows):
    ok = [r["summary"] for r in rows if r["status"] == "ok"]
    return {
        "files": len(rows),
        "done": len(ok),
        "failed": sum(1 for r in rows if r["status"] == "failed"),
        "missing": sum(1 for r in rows if r["status"] == "missing"),
        "with_diver": sum(1 for s in ok if s.get("diver_frames", 0) > 0),
        "frames": sum(s.get("frames", 0) for s in ok),
        "duration_s": round(sum(s.get("duration_s", 0.0) for s in ok), 3),
        "diver_seconds": round(sum(s.get("diver_seconds", 0.0) for s in ok), 3),
        "analysis_seconds": round(sum(s.get("analysis_seconds", 0.0) for s in ok), 3),
    }


def write_report(out, plan):
    rows = collect(out, plan)
    totals = totals_of(rows)
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=CSV_FIELDS, lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow(_csv_row(row))
    batch_files.write_text_atomic(os.path.join(out, "summary.csv"), buffer.getvalue())
    batch_files.write_text_atomic(os.path.join(out, "report.html"), render_html(rows, totals, plan))
    return totals


def clock(seconds):
    seconds = float(seconds or 0)
    h, rem = divmod(int(round(seconds)), 3600)
    m, s = divmod(rem, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


def _instant(seconds):
    """m:ss.s, for a moment within a clip."""
    seconds = max(0.0, float(seconds or 0))
    m, s = divmod(seconds, 60)
    h, m = divmod(int(m), 60)
    return f"{h}:{m:02d}:{s:04.1f}" if h else f"{m}:{s:04.1f}"


def _timeline_svg(summary):
    bins = summary.get("timeline") or []
    if not bins:
        return ""
    n = len(bins)
    rects = "".join(
        f'<rect x="{i}" y="0" width="1.02" height="10" fill-opacity="{v:.2f}"/>'
        for i, v in enumerate(bins) if v > 0)
    label = html.escape(f"diver present {summary.get('diver_seconds', 0)} s of "
                        f"{summary.get('duration_s', 0)} s")
    return (f'<svg class="timeline" viewBox="0 0 {n} 10" preserveAspectRatio="none" role="img" '
            f'aria-label="{label}"><rect class="bg" x="0" y="0" width="{n}" height="10"/>{rects}</svg>')


def _thumb_html(row):
    e, s = row["entry"], row["summary"]
    w, h = s.get("width") or 1, s.get("height") or 1
    if not s["outputs"].get("thumbnail"):
        return (f'<figure class="thumb"><div class="frame missing" style="aspect-ratio:{w}/{h}">'
                "no thumbnail</div><figcaption>the frame did not decode a second time</figcaption></figure>")
    src = html.escape(os.path.join(e["dir"], s["outputs"]["thumbnail"]))
    best = s.get("best") or {}
    marks = ""
    if best.get("box"):
        x, y, bw, bh = best["box"]
        marks += f'<rect class="box" x="{x}" y="{y}" width="{bw}" height="{bh}"/>'
    if len(best.get("trail") or []) > 1:
        points = " ".join(f"{px},{py}" for px, py in best["trail"])
        marks += f'<polyline class="trail" points="{points}"/>'
        px, py = best["trail"][-1]
        marks += f'<circle class="head" cx="{px}" cy="{py}" r="{max(w, h) / 120:.1f}"/>'
    caption = (f"t = {_instant(best.get('time_s'))}, confidence {best['confidence']:.2f}"
               if best.get("confidence") is not None else "no diver tracked: the middle frame")
    return (f'<figure class="thumb"><div class="frame" style="aspect-ratio:{w}/{h}">'
            f'<img src="{src}" alt="frame of {html.escape(batch_files.display(os.path.basename(e["path"])))}">'
            f'<svg viewBox="0 0 {w} {h}" preserveAspectRatio="none">{marks}</svg></div>'
            f"<figcaption>{html.escape(caption)}</figcaption></figure>")


def _segments_html(summary):
    segments = summary.get("segments") or []
    if not segments:
        return "none"
    items = []
    for seg in segments[:6]:
        where = ""
        if "x" in seg:
            horizontal = "left" if seg["x"] < 0.33 else "right" if seg["x"] > 0.67 else "centre"
            vertical = "top" if seg["y"] < 0.33 else "bottom" if seg["y"] > 0.67 else "middle"
            where = f", {vertical} {horizontal}"
        items.append(f"{_instant(seg['start_s'])}–{_instant(seg['end_s'])} ({seg['seconds']:.1f} s{where})")
    more = f" and {len(segments) - 6} more" if len(segments) > 6 else ""
    return html.escape("; ".join(items) + more)


STYLE = """
body{font:14px/1.4 system-ui,sans-serif;margin:24px;color:#1b2630;background:#f4f7f9}
h1{font-size:22px;margin:0 0 4px} .sub{color:#566;margin:0 0 16px}
table{border-collapse:collapse;width:100%;background:#fff}
th,td{border-bottom:1px solid #dde4ea;padding:8px;text-align:left;vertical-align:top}
th{background:#e8eef3;font-weight:600} td.num,th.num{text-align:right;font-variant-numeric:tabular-nums}
.totals td{font-weight:600;background:#eef4f8}
.thumb{margin:0;width:240px} .frame{position:relative;width:240px}
.frame img,.frame svg{position:absolute;inset:0;width:100%;height:100%;display:block}
.frame svg .box{fill:none;stroke:#ff3b30;stroke-width:3;vector-effect:non-scaling-stroke}
.frame svg .trail{fill:none;stroke:#ffd60a;stroke-width:2;vector-effect:non-scaling-stroke}
.frame svg .head{fill:#ffd60a}
.frame.missing{display:flex;align-items:center;justify-content:center;background:#dde4ea;color:#566}
figcaption{font-size:12px;color:#566}
.timeline{width:240px;height:14px;display:block;margin-top:6px}
.timeline rect{fill:#0a84ff} .timeline rect.bg{fill:#dde4ea;fill-opacity:1}
.status-failed{color:#b00020} .path{word-break:break-all;font-weight:600}
.warn{color:#8a5a00;font-size:12px} .settings{color:#566;font-size:12px}
"""


def render_html(rows, totals, plan):
    ok_rows = [r for r in rows if r["status"] == "ok"]
    other = [r for r in rows if r["status"] != "ok"]
    body = []
    for r in ok_rows:
        s, e = r["summary"], r["entry"]
        links = [f'<a href="{html.escape(os.path.join(e["dir"], s["outputs"]["track"]))}">track</a>',
                 f'<a href="{html.escape(os.path.join(e["dir"], "summary.json"))}">summary</a>']
        if s["outputs"].get("annotated"):
            links.append(f'<a href="{html.escape(os.path.join(e["dir"], s["outputs"]["annotated"]))}">annotated video</a>')
        warnings = "".join(f'<div class="warn">{html.escape(w)}</div>' for w in s.get("warnings", [])[:3])
        own = {k: v for k, v in (s.get("settings") or {}).items() if plan.get("settings", {}).get(k) != v}
        if own:
            presets = ", ".join(batch_files.display(p) for p in e.get("presets", []))
            warnings += ('<div class="settings">settings of its own: ' +
                         html.escape(", ".join(f"{k}={v}" for k, v in sorted(own.items())) +
                                     (f" (from {presets})" if presets else "")) + "</div>")
        conf = "–" if s.get("mean_confidence") is None else f"{s['mean_confidence']:.2f}"
        body.append(
            f'<tr class="file" data-path="{html.escape(batch_files.display(e["path"]))}">'
            f"<td>{_thumb_html(r)}{_timeline_svg(s)}</td>"
            f'<td><div class="path">{html.escape(batch_files.display(os.path.basename(e["path"])))}</div>'
            f'<div>{html.escape(batch_files.display(os.path.dirname(e["path"])))}</div>'
            f'<div>{s.get("width")}x{s.get("height")}, {s.get("frame_rate") or "?"} frames/s</div>'
            f"<div>diver: {_segments_html(s)}</div><div>{' · '.join(links)}</div>{warnings}</td>"
            f'<td class="num">{clock(s.get("duration_s"))}</td>'
            f'<td class="num" data-col="diver_seconds">{s.get("diver_seconds", 0):.1f}</td>'
            f'<td class="num">{s.get("tracks", 0)}</td><td class="num">{conf}</td>'
            f'<td class="num">{s.get("frames", 0)}</td><td class="num">{s.get("analysis_fps") or "–"}</td></tr>')
    failures = "".join(
        f'<tr class="problem"><td class="path">{html.escape(batch_files.display(r["entry"]["path"]))}</td>'
        f'<td class="status-{r["status"]}">{r["status"]}</td><td>{html.escape(r.get("error", ""))}</td></tr>'
        for r in other)
    failures_html = (
        f'<h2>Not analysed ({len(other)})</h2><table id="problems"><tr><th>file</th><th>status</th>'
        f"<th>error</th></tr>{failures}</table>") if other else ""
    settings = ", ".join(f"{k}={v}" for k, v in sorted(plan.get("settings", {}).items())) or "the elements' defaults"
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>Dive archive: diver report</title>
<meta name="viewport" content="width=device-width,initial-scale=1"><style>{STYLE}</style></head>
<body data-files="{totals['files']}" data-done="{totals['done']}" data-failed="{totals['failed']}">
<h1>Dive archive: where the divers are</h1>
<p class="sub">{totals['files']} files: {totals['done']} analysed, {totals['failed']} failed,
{totals['missing']} not yet analysed. Generated {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}
by divertrack-batch; settings: {html.escape(settings)}. A diver is present in a frame when its
track is <em>tracking</em>; the strip under each thumbnail is the clip's timeline, blue where a diver is present;
the thumbnail is the frame tracked most confidently, the red box the diver there, the yellow line the track's last 2 s.</p>
<table id="files"><thead><tr><th>best frame and timeline</th><th>file</th><th class="num">duration</th>
<th class="num">diver s</th><th class="num">tracks</th><th class="num">mean confidence</th>
<th class="num">frames</th><th class="num">analysis frames/s</th></tr></thead>
<tbody>{''.join(body)}</tbody>
<tfoot><tr class="totals"><td>Totals: {totals['done']} files, {totals['with_diver']} with a diver</td>
<td id="total-files" data-value="{totals['done']}">{totals['done']} analysed</td>
<td class="num" id="total-duration" data-value="{totals['duration_s']}">{clock(totals['duration_s'])}</td>
<td class="num" id="total-diver-seconds" data-value="{totals['diver_seconds']}">{totals['diver_seconds']:.1f}</td>
<td></td><td></td><td class="num" id="total-frames" data-value="{totals['frames']}">{totals['frames']}</td><td></td></tr></tfoot>
</table>
{failures_html}
<script>
// For people and for the headless check (tests/batch): how many rows' thumbnails loaded.
window.addEventListener('load', function () {{
  var rows = document.querySelectorAll('#files tr.file'), loaded = 0;
  rows.forEach(function (row) {{
    var img = row.querySelector('img');
    if (img && img.complete && img.naturalWidth > 0) loaded++; else row.classList.add('no-image');
  }});
  document.body.setAttribute('data-rows', rows.length);
  document.body.setAttribute('data-images-loaded', loaded);
}});
</script>
</body></html>
"""
