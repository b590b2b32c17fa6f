"""report.html in headless Chromium (Debian's chromium): the page renders, every analysed
file's row has its thumbnail loaded, the totals on the page match summary.csv, the broken
files are listed with their errors, and the page asks for nothing from the network.

  test_batch_report.py WORK_DIR ARCHIVE_DIR     (leaves WORK_DIR/report-screenshot.png)
"""

import html.parser
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import batch_test_lib as lib  # noqa: E402


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def headless(browser, profile, *args):
    # --no-sandbox: the test may run as root (CI), where Chromium's sandbox refuses to start.
    cmd = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
           f"--user-data-dir={profile}", "--virtual-time-budget=5000", *args]
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=120)


class Page(html.parser.HTMLParser):
    """The attributes of the page's elements, after Chromium ran its script."""

    def __init__(self):
        super().__init__()
        self.body, self.ids, self.rows, self.problems, self.remote = {}, {}, 0, 0, []
        self._in_problems = False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "body":
            self.body = a
        if "id" in a:
            self.ids[a["id"]] = a
        if tag == "tr" and "file" in a.get("class", "").split():
            self.rows += 1
        if tag == "tr" and "problem" in a.get("class", "").split():
            self.problems += 1
        for key in ("src", "href"):
            if re.match(r"^(https?:)?//", a.get(key, "")):
                self.remote.append(a[key])


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n":
        raise AssertionError(f"{path} is not a PNG")
    return int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")


def screenshot_is_drawn(path):
    """Not a blank page: decoded with GStreamer, the screenshot's pixels vary, and the
    thumbnails' column holds many colours (the water, the diver)."""
    import gi
    gi.require_version("Gst", "1.0")
    from gi.repository import Gst
    Gst.init(None)
    pipeline = Gst.parse_launch("filesrc name=f ! pngdec ! videoconvert ! video/x-raw,format=RGB ! appsink name=s")
    pipeline.get_by_name("f").set_property("location", path)
    pipeline.set_state(Gst.State.PLAYING)
    sample = pipeline.get_by_name("s").emit("try-pull-sample", 10 * Gst.SECOND)
    pipeline.set_state(Gst.State.NULL)
    if sample is None:
        raise AssertionError("the screenshot does not decode")
    s = sample.get_caps().get_structure(0)
    width, height = s.get_value("width"), s.get_value("height")
    ok, info = sample.get_buffer().map(Gst.MapFlags.READ)
    data = bytes(info.data)
    sample.get_buffer().unmap(info)
    stride = (width * 3 + 3) // 4 * 4
    colours = set()
    for y in range(150, height, 7):
        row = data[y * stride: y * stride + 3 * min(width, 300)]
        for x in range(30, len(row) - 3, 21):
            colours.add(row[x:x + 3])
    return len(colours)


def main():
    browser = chromium()
    if browser is None:
        print("Chromium is not installed (scripts/install-deps.sh installs Debian's chromium)")
        return lib.SKIP
    work = os.path.abspath(sys.argv[1])
    root = lib.archive(os.path.abspath(sys.argv[2]))
    out = os.path.join(work, "report-out")
    shutil.rmtree(out, ignore_errors=True)
    lib.run_batch(out, [root], "-j", "2", check_status=(3,))
    rows = lib.csv_rows(out)
    ok_rows = [r for r in rows if r["status"] == "ok"]
    report = "file://" + os.path.join(out, "report.html")

    with tempfile.TemporaryDirectory() as profile:
        dom = headless(browser, profile, "--dump-dom", report)
        if dom.returncode != 0 or "<body" not in dom.stdout:
            print(dom.stderr[-2000:])
            raise AssertionError(f"chromium --dump-dom failed (exit {dom.returncode})")
        shot = os.path.join(work, "report-screenshot.png")
        if os.path.exists(shot):
            os.remove(shot)
        run = headless(browser, profile, "--window-size=1280,1800", f"--screenshot={shot}", report)
        if run.returncode != 0 or not os.path.exists(shot):
            print(run.stderr[-2000:])
            raise AssertionError(f"chromium --screenshot failed (exit {run.returncode})")

    page = Page()
    page.feed(dom.stdout)
    lib.check(page.body.get("data-rows") is not None, "the page's script ran (body data-rows set)")
    lib.check(page.rows == len(ok_rows) == 20, f"one row per analysed file ({page.rows})")
    lib.check(page.body.get("data-images-loaded") == str(len(ok_rows)),
              f"every row's thumbnail loaded ({page.body.get('data-images-loaded')} of {len(ok_rows)})")
    lib.check(page.problems == 2, "the two broken files are listed under 'Not analysed'")
    lib.check(not page.remote, f"no network resource on the page ({page.remote[:3]})")

    def total(element_id):
        return float(page.ids[element_id]["data-value"])

    lib.check(int(total("total-files")) == len(ok_rows), "the files total matches summary.csv")
    lib.check(int(total("total-frames")) == sum(int(r["frames"]) for r in ok_rows), "the frames total matches")
    lib.check(abs(total("total-duration") - sum(float(r["duration_s"]) for r in ok_rows)) < 0.01,
              "the duration total matches")
    lib.check(abs(total("total-diver-seconds") - sum(float(r["diver_seconds"]) for r in ok_rows)) < 0.01,
              "the diver-seconds total matches")
    lib.check(any(float(r["diver_seconds"]) > 0 for r in ok_rows) and
              any(float(r["diver_seconds"]) == 0 for r in ok_rows),
              "the archive has clips with a diver and clips without")

    width, height = png_size(shot)
    lib.check((width, height) == (1280, 1800), f"the screenshot is the window's size ({width}x{height})")
    colours = screenshot_is_drawn(shot)
    lib.check(colours > 200, f"the screenshot shows the thumbnails ({colours} colours in their column)")
    print(f"screenshot: {shot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
