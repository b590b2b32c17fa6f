"""What a batch analyses: the video files under its inputs, and the settings each one gets
(the batch's, then the presets of its folders), checked before anything runs."""

import glob
import hashlib
import os

import batch_files

VIDEO_EXTENSIONS = {
    ".mp4", ".m4v", ".mov", ".mkv", ".webm", ".avi", ".ogv", ".ogg", ".mts", ".m2ts", ".ts",
    ".mpg", ".mpeg", ".wmv", ".flv", ".3gp", ".mxf", ".dv", ".y4m",
}
PRESET_NAME = "divertrack-batch.preset"
ANALYSED_ELEMENTS = ("fouriergait", "colorblob", "diverfuse", "divercontrolsink", "diveroverlay")
GLOB_CHARS = set("*?[")


class InputError(Exception):
    pass


def parse_settings_lines(lines, origin):
    """'element.property = value' lines (# comments, blank lines) into a dict."""
    settings = {}
    for number, raw in enumerate(lines, 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        if "=" not in line:
            raise InputError(f"{origin}:{number}: expected element.property = value, got {raw.strip()!r}")
        key, value = (part.strip() for part in line.split("=", 1))
        element, _, prop = key.partition(".")
        if element not in ANALYSED_ELEMENTS or not prop:
            raise InputError(f"{origin}:{number}: {key!r}: the element must be one of "
                             f"{', '.join(ANALYSED_ELEMENTS)}, as element.property")
        settings[key] = value
    return settings


def read_preset(path):
    with open(path, encoding="utf-8") as f:
        return parse_settings_lines(f.readlines(), path)


def _is_video_name(name):
    # Hidden files include macOS's AppleDouble "._GOPR0001.MP4": metadata, not video.
    return not name.startswith(".") and os.path.splitext(name)[1].lower() in VIDEO_EXTENSIONS


def _walk(root):
    """Video files under root, symlinked folders followed (each real folder once)."""
    seen = set()
    for folder, dirs, files in os.walk(root, followlinks=True):
        real = os.path.realpath(folder)
        if real in seen:
            dirs[:] = []
            continue
        seen.add(real)
        dirs[:] = sorted(d for d in dirs if not d.startswith("."))
        for name in sorted(files):
            if _is_video_name(name):
                yield os.path.join(folder, name)


def _glob_root(pattern):
    """The folder before a glob's first wildcard: presets are looked up to it."""
    parts = os.path.abspath(pattern).split(os.sep)
    fixed = []
    for part in parts[:-1]:
        if GLOB_CHARS & set(part):
            break
        fixed.append(part)
    return os.sep.join(fixed) or os.sep


def expand(inputs, list_files):
    """(file, root) pairs in input order; root is where presets are looked up to: the folder
    named on the command line, a glob's fixed folder, or a named file's own folder."""
    found = []
    for item in inputs:
        if os.path.isdir(item):
            root = os.path.abspath(item)
            found += [(path, root) for path in _walk(root)]
        elif os.path.lexists(item):  # a file, or a broken link (it fails, and is listed)
            path = os.path.abspath(item)
            found.append((path, os.path.dirname(path)))
        elif GLOB_CHARS & set(item):
            matches = [m for m in sorted(glob.glob(item, recursive=True))
                       if os.path.isfile(m) and _is_video_name(os.path.basename(m))]
            if not matches:
                raise InputError(f"{item}: no video file matches")
            root = _glob_root(item)
            found += [(os.path.abspath(m), root) for m in matches]
        else:
            raise InputError(f"{item}: no such file or folder")
    for list_file in list_files:
        try:
            with open(list_file, encoding="utf-8", errors="surrogateescape") as f:
                lines = f.readlines()
        except OSError as e:
            raise InputError(f"--list {list_file}: {e.strerror}")
        base = os.path.dirname(os.path.abspath(list_file))
        for line in lines:
            line = line.strip()
            if line and not line.startswith("#"):
                path = os.path.abspath(os.path.join(base, line))
                found.append((path, os.path.dirname(path)))
    seen, unique = set(), []
    for path, root in found:
        real = os.path.realpath(path)
        if real not in seen:
            seen.add(real)
            unique.append((path, root))
    return unique


def folder_presets(path, root):
    """The preset files from root down to the file's folder, outermost first."""
    chain, folder = [], os.path.dirname(path)
    while True:
        candidate = os.path.join(folder, PRESET_NAME)
        if os.path.isfile(candidate):
            chain.append(candidate)
        if folder == root or os.path.dirname(folder) == folder or not folder.startswith(root):
            break
        folder = os.path.dirname(folder)
    return list(reversed(chain))


def output_dir(path):
    """files/NAME-HASH: readable, and unique per path (two cameras' GOPR0001.MP4 differ)."""
    name = os.path.basename(path)
    safe = "".join(c if c.isascii() and (c.isalnum() or c in "-_.") else "_" for c in name)[:80]
    return os.path.join("files", f"{safe}-{hashlib.sha1(os.fsencode(path)).hexdigest()[:10]}")


def plan_entries(inputs, list_files, batch_settings, annotate):
    """The plan's files: path, size, mtime (None when unreadable: the task reports it),
    settings after the folder presets, and where the outputs go."""
    entries = []
    for index, (path, root) in enumerate(expand(inputs, list_files)):
        try:
            st = os.stat(path)
            size, mtime = st.st_size, st.st_mtime_ns
        except OSError:
            size = mtime = None
        settings = dict(batch_settings)
        presets = folder_presets(path, root)
        for preset in presets:
            settings.update(read_preset(preset))
        entries.append({"index": index, "path": path, "size": size, "mtime_ns": mtime,
                        "dir": output_dir(path), "settings": settings, "presets": presets,
                        "settings_key": batch_files.settings_key(settings, annotate)})
    if not entries:
        raise InputError("no video files among the inputs (extensions: " + " ".join(sorted(VIDEO_EXTENSIONS)) + ")")
    return entries


# --- the settings, checked on throwaway elements ----------------------------------------------


def _value_error(spec, value, got):
    """What the property takes, when value is not what it took (None when it is)."""
    from gi.repository import GObject
    fundamental = spec.value_type.fundamental
    integers = (GObject.TYPE_INT, GObject.TYPE_UINT, GObject.TYPE_LONG, GObject.TYPE_ULONG,
                GObject.TYPE_INT64, GObject.TYPE_UINT64)
    if fundamental == GObject.TYPE_BOOLEAN:
        wanted = {"true": True, "yes": True, "1": True, "false": False, "no": False, "0": False}.get(value.lower())
        return None if wanted is not None and wanted == got else "true or false"
    if fundamental in integers:
        takes = f"an integer from {spec.minimum} to {spec.maximum}"
        try:
            return None if int(value, 0) == got else takes
        except ValueError:
            return takes
    if fundamental in (GObject.TYPE_FLOAT, GObject.TYPE_DOUBLE):
        takes = f"a number from {spec.minimum:g} to {spec.maximum:g}"
        try:
            wanted = float(value)
        except ValueError:
            return takes
        return None if abs(wanted - got) <= 1e-6 * max(1.0, abs(wanted)) else takes
    if fundamental == GObject.TYPE_ENUM:
        names = {got.value_nick, got.value_name, str(int(got))}
        nicks = ", ".join(v.value_nick for v in spec.enum_class.__enum_values__.values())
        return None if value in names else f"one of {nicks}"
    if fundamental == GObject.TYPE_STRING:
        return None if got == value else "a string"
    return None  # flags, boxed: gst-launch-1.0's own parsing decides


def check_elements(settings, annotate):
    """The elements are installed, every element.property is a writable property, and every
    value is one the property takes: set on a throwaway element and read back (GStreamer
    ignores a value it cannot parse, or clamps one out of range, with only a log line)."""
    import gi
    gi.require_version("Gst", "1.0")
    from gi.repository import Gst
    Gst.init(None)
    needed = ["fouriergait", "colorblob", "diverfuse", "divercontrolsink", "uridecodebin",
              "videoconvert", "videoscale", "pngenc"]
    if annotate:
        needed += ["diveroverlay", "vp8enc", "webmmux"]
    missing = [name for name in needed if Gst.ElementFactory.find(name) is None]
    if missing:
        raise InputError(f"GStreamer elements not found: {', '.join(missing)} (build the tree with "
                         "scripts/build.sh, or set GST_PLUGIN_PATH to its build/plugins)")
    for key, value in settings.items():
        element_name, prop = key.split(".", 1)
        if element_name == "diveroverlay" and not annotate:
            raise InputError(f"{key}: diveroverlay draws only the annotated video (--annotate)")
        element = Gst.ElementFactory.make(element_name, None)
        spec = element.find_property(prop)
        if spec is None:
            raise InputError(f"{key}: {element_name} has no property {prop!r} (gst-inspect-1.0 {element_name})")
        if not spec.flags & 2:  # G_PARAM_WRITABLE
            raise InputError(f"{key}: {element_name}'s {prop} is read-only")
        Gst.util_set_object_arg(element, prop, str(value))
        problem = _value_error(spec, str(value), element.get_property(prop))
        if problem:
            raise InputError(f"{key} = {value}: {element_name}'s {prop} takes {problem}")
