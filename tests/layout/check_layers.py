#!/usr/bin/env python3
"""src/ keeps its shape: plain C++ (no GStreamer or GLib header), every project include by
area path, and an area includes only itself, common/ and the areas before it in the order the
data flows. Prints each offending include; exits 1 if there is any."""
import pathlib
import re
import sys

# The data flow: frame -> samples -> spectra -> scores -> candidates -> track -> commands.
# scene/ (the synthetic dive) needs none of the others.
ORDER = ['common', 'gait', 'colour', 'fusion', 'control', 'overlay', 'scene']
ALLOWED = {
    'common': {'common'},
    'gait': {'common', 'gait'},
    'colour': {'common', 'colour'},
    'fusion': {'common', 'fusion'},
    'control': {'common', 'control'},
    'overlay': {'common', 'overlay'},
    'scene': {'common', 'scene'},
}
FORBIDDEN = re.compile(r'#include\s*[<"](gst/|glib|gio/|gobject/)')
PROJECT = re.compile(r'#include\s*"([^"]+)"')


def main(src):
    problems = []
    files = sorted(p for p in src.rglob('*') if p.suffix in ('.h', '.cpp'))
    for path in files:
        rel = path.relative_to(src)
        area = rel.parts[0]
        if area not in ALLOWED:
            problems.append(f'{rel}: not in an area folder ({", ".join(ORDER)})')
            continue
        for n, line in enumerate(path.read_text().splitlines(), 1):
            if FORBIDDEN.search(line):
                problems.append(f'{rel}:{n}: src/ has no GStreamer or GLib: {line.strip()}')
            m = PROJECT.search(line)
            if not m:
                continue
            target = m.group(1)
            if not (src / target).is_file():
                problems.append(f'{rel}:{n}: "{target}" is not an area path under src/')
                continue
            if target.split('/')[0] not in ALLOWED[area]:
                problems.append(f'{rel}:{n}: {area}/ may not include {target} '
                                f'(allowed: {", ".join(sorted(ALLOWED[area]))})')
    for p in problems:
        print(p)
    print(f'{len(files)} files, {len(problems)} problems')
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main(pathlib.Path(sys.argv[1])))
