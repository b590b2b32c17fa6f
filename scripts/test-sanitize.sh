#!/usr/bin/env bash
# The test suites under AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer,
# built by gcc in their own directory (BUILD_DIR, default build-asan). Any report fails the
# test it happens in. Ends with one line "N passed, N failed". Arguments go to `meson test`.
#
# Left out: `eval` (17 runs of 1800 frames each, the slowest suite uninstrumented; ASan's
# slowdown would take it past CI's budget, and it drives the same code as the pipeline, sizes
# and fuzz tests, which run here), `realdata` (a sweep of settings over vtest.avi: 457 s
# instrumented, over the same code paths as the fuzz tests' arbitrary frames), `soak` (its resident-memory check would measure ASan's
# quarantine, not us; the plain run has it, and LeakSanitizer checks every other test at exit)
# and `interpreted` (tests driven by Python or Node, the install and devenv checks: the
# preloaded runtime would report the interpreters' and system tools' own allocations).
set -uo pipefail
cd "$(dirname "$0")/.."
. scripts/test-common.sh
build_dir="${BUILD_DIR:-build-asan}"
root="$(pwd)"

# Without introspection: g-ir-scanner runs an instrumented dump program at build time, and
# LeakSanitizer fails it on GLib's type-system allocations. The typelib's tests are in suite
# `interpreted`, which this run leaves out anyway.
build_for_tests "$build_dir" -Db_sanitize=address,undefined -Db_lundef=false \
  -Dbenchmarks=disabled -Dintrospection=disabled

# fast_unwind_on_malloc=0: full allocation stacks, which tests/sanitizer/lsan.supp needs.
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:fast_unwind_on_malloc=0:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1"
export UBSAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizer/lsan.supp:print_suppressions=0"

meson test -C "$build_dir" --print-errorlogs --num-processes "${JOBS:-$(nproc)}" \
  --no-suite eval --no-suite realdata --no-suite soak --no-suite interpreted \
  --timeout-multiplier 4 "$@"
finish_tests $? "$build_dir/meson-logs/testlog.json"
