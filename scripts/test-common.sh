# Sourced by the test scripts (test.sh, test-sanitize.sh, test-valgrind.sh): the steps each
# runs around its own `meson test`.

# build_for_tests BUILD_DIR [MESON_SETUP_OPTION...]: installs what is missing and builds;
# on failure prints the summary line and exits.
build_for_tests() {
  local dir="$1"
  shift
  scripts/install-deps.sh || { echo "0 passed, 1 failed"; exit 1; }
  if ! BUILD_DIR="$dir" scripts/build.sh "$@"; then
    echo "build failed"
    echo "0 passed, 1 failed"
    exit 1
  fi
}

# finish_tests MESON_STATUS TESTLOG_JSON: prints "N passed, N failed" and exits non-zero when
# meson or any test failed.
finish_tests() {
  local status="$1"
  scripts/test-summary.py "$2"
  local summary=$?
  [ "$status" -eq 0 ] && [ "$summary" -eq 0 ]
  exit
}
