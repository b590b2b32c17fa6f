"""What a batch analyses: the video files under its inputs, and the settings each one gets
(the batch's, then the presets of its folders), checked before anything runs."""

import functools
import glob
import hashlib
import math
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


@functools.lru_cache(maxsize=None)
def _read_preset_cached(path):
    with open(path, encoding="utf-8") as f:
        return parse_settings_lines(f.readlines(), path)


def read_preset(path):
    """A preset file's settings; each file is read once per batch command."""
    return dict(_read_preset_cached(path))


def _is_video_name(name):
    # Hidden files include macOS's AppleDouble "._GOPR0001.MP4": metadata, not video.
    return not name.startswith(".") and os.path.splitext(name)[1].lower() in VIDEO_EXTENSIONS


def _walk(root):
    """Video files under root, symlinked folders followed (each real folder once)."""
    def unreadable(error):
        # A folder left out silently would drop its files from the plan, and the report.
        raise InputError(f"cannot read {error.filename}: {error.strerror}")

    seen = set()
    for folder, dirs, files in os.walk(root, followlinks=True, onerror=unreadable):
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


# Properties a batch must not set: they would rename the element (every later setting would
# miss it), or move the outputs the batch itself places.
UNSETTABLE = {"name", "parent", "location"}


def _parse_as(type_name, text):
    """text parsed as gst-launch-1.0 parses a property value of that type, or None."""
    from gi.repository import Gst
    if type_name == "gchararray" and not text.startswith('"'):
        text = '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'
    try:
        parsed = Gst.Structure.from_string(f"check, v=({type_name}){text}")
    except TypeError:
        return None
    structure = parsed[0] if isinstance(parsed, tuple) else parsed
    return None if structure is None else (structure.get_value("v"),)


def _value_problem(element, prop, spec, value):
    """Why element.prop = value would not take effect (None when it does): the value is parsed
    as GStreamer parses it, set, and read back (an unparsable value is ignored, one out of
    range refused, both with only a log line)."""
    from gi.repository import GObject, Gst
    if prop in UNSETTABLE:
        return "nothing from a batch (the batch sets it itself)"
    fundamental = spec.value_type.fundamental
    if fundamental in (GObject.TYPE_OBJECT, GObject.TYPE_POINTER, GObject.TYPE_BOXED):
        return "an object, which a batch cannot set"
    numbers = (GObject.TYPE_INT, GObject.TYPE_UINT, GObject.TYPE_LONG, GObject.TYPE_ULONG,
               GObject.TYPE_INT64, GObject.TYPE_UINT64, GObject.TYPE_FLOAT, GObject.TYPE_DOUBLE)
    takes = (f"a number from {spec.minimum:g} to {spec.maximum:g}" if fundamental in numbers else
             "one of " + ", ".join(v.value_nick for v in spec.enum_class.__enum_values__.values())
             if fundamental == GObject.TYPE_ENUM else f"a {spec.value_type.name} value")
    parsed = _parse_as(spec.value_type.name, value)
    if parsed is None:
        return takes
    wanted = parsed[0]
    if isinstance(wanted, float) and not math.isfinite(wanted):
        return takes
    Gst.util_set_object_arg(element, prop, value)
    got = element.get_property(prop)
    if fundamental == GObject.TYPE_ENUM:
        return None if int(got) == int(wanted) else takes
    return None if got == wanted else takes


def check_elements(pairs, annotate):
    """The elements are installed, every element.property is a writable property, and every
    value is one the property takes. pairs: {(key, value): where it was set}, every
    distinct pair of every file (a preset's value is checked even where another wins)."""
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
    for (key, value), origin in pairs.items():
        where = f"{origin}: " if origin else ""
        element_name, prop = key.split(".", 1)
        if element_name == "diveroverlay" and not annotate:
            raise InputError(f"{where}{key}: diveroverlay draws only the annotated video (--annotate)")
        element = Gst.ElementFactory.make(element_name, None)
        spec = element.find_property(prop)
        if spec is None:
            raise InputError(f"{where}{key}: {element_name} has no property {prop!r} (gst-inspect-1.0 {element_name})")
        if not spec.flags & 2:  # G_PARAM_WRITABLE
            raise InputError(f"{where}{key}: {element_name}'s {prop} is read-only")
        problem = _value_problem(element, prop, spec, str(value))
        if problem:
            raise InputError(f"{where}{key} = {value}: {element_name}'s {prop} takes {problem}")
