"""The batch's files on disk: whole-or-absent writes, and when a file's outputs are done."""

import hashlib
import json
import os


def read_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def remove_if_present(path):
    try:
        os.remove(path)
    except FileNotFoundError:
        pass


def fsync_path(path):
    """Flushes a file (or a folder's entries) to the disk."""
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def write_json_atomic(path, data):
    write_text_atomic(path, json.dumps(data, indent=1))


def write_text_atomic(path, text):
    """Written under a .part name, flushed to the disk, then renamed: whole or absent."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    part = f"{path}.part.{os.getpid()}"
    with open(part, "w", encoding="utf-8", newline="") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(part, path)


def settings_key(settings, annotate):
    """What the outputs depend on besides the file: a re-run with other settings, or with
    --annotate, analyses the file again."""
    blob = json.dumps({"settings": settings, "annotate": bool(annotate)}, sort_keys=True)
    return hashlib.sha1(blob.encode()).hexdigest()[:16]


def display(path):
    """A path as text for people (CSV, HTML): bytes that are not UTF-8 become U+FFFD."""
    return path.encode("utf-8", "surrogateescape").decode("utf-8", "replace")


def summary_is_current(entry, summary):
    """The summary is whole, ok, and of this very file (path, size, mtime) and settings."""
    if not summary or summary.get("status") != "ok":
        return False
    source = summary.get("source", {})
    return ((source.get("path"), source.get("size"), source.get("mtime_ns")) ==
            (entry["path"], entry["size"], entry["mtime_ns"]) and
            summary.get("settings_key") == entry["settings_key"])


def failure_is_current(entry, failure):
    return bool(failure) and (failure.get("size"), failure.get("mtime_ns"), failure.get("settings_key")) == (
        entry["size"], entry["mtime_ns"], entry["settings_key"])


def is_done(out, entry):
    return summary_is_current(entry, read_json(os.path.join(out, entry["dir"], "summary.json")))
