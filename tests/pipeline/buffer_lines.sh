# Sourced by run_examples.sh and run_sizes.sh. buffer_lines FILE: the JSON lines
# divercontrolsink wrote for buffers. It also writes a failsafe line whenever no buffer came for
# its timeout, which a slow machine (or the sanitizers) can make happen mid-stream.
buffer_lines() {
  grep -vc '"failsafe": "timeout"' "$1" || true
}
