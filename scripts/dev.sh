#!/usr/bin/env bash
# One entry point for people and CI:
#   scripts/dev.sh run   install dependencies, build, start Samuel Studio
#   scripts/dev.sh test  install dependencies, build (warnings are errors), run every test, also
#                        under clang-tidy, the fuzzers and the sanitizers
#   scripts/dev.sh build install dependencies and build only
# Extra arguments after `run` go to samuel-studio.
set -euo pipefail
cd "$(dirname "$0")/.."
what="${1:-run}"
shift || true

bash scripts/install-deps.sh
jobs="$(nproc)"
# ccache keys relative to the checkout, so a fresh clone (CI) reuses what an earlier build of
# the same sources compiled.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}" CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-true}"

case "$what" in
  build)
    cmake --preset dev >/dev/null
    cmake --build --preset dev -j "$jobs"
    ;;
  run)
    cmake --preset dev >/dev/null
    cmake --build --preset dev -j "$jobs"
    if [[ -z "${DISPLAY:-}${WAYLAND_DISPLAY:-}" && -z "${QT_QPA_PLATFORM:-}" ]]; then
      echo "No display found: starting Samuel Studio under Xvfb (set DISPLAY to use yours)." >&2
      exec xvfb-run -a -s "-screen 0 1600x1000x24" build/dev/app/samuel-studio "$@"
    fi
    exec build/dev/app/samuel-studio "$@"
    ;;
  test)
    # What the checkout holds before: at the end, nothing a build or a test ran may have added
    # to it (build/ and the robot test's node_modules are the only places they write).
    export PYTHONDONTWRITEBYTECODE=1
    checkout() {
      git status --porcelain --ignored --untracked-files=all 2>/dev/null |
        grep -vE '^!! (build/|tests/robot/node_modules/|\.cache/)' || true
    }
    before=$(checkout)
    # 1. The core alone, without Qt: it must configure, build and pass its tests.
    cmake --preset core-only >/dev/null
    cmake --build --preset core-only -j "$jobs"
    ctest --preset core-only -j "$jobs"
    # 2. Everything, warnings as errors.
    cmake --preset ci >/dev/null
    cmake --build --preset ci -j "$jobs"
    # The robot link's interop test uses the ecosystem's own client (npm roslib).
    npm ci --prefix tests/robot --no-audit --no-fund --loglevel=error ||
      echo "dev.sh: npm could not install roslib; the interop test will be skipped" >&2
    QT_QPA_PLATFORM=offscreen ctest --preset ci -j "$jobs"
    # clang-tidy over the core, .clang-tidy's checks as errors.
    run-clang-tidy -quiet -p build/ci -j "$jobs" -extra-arg=-Wno-unknown-warning-option \
      "$PWD/core/.*\.cpp$" > build/ci/clang-tidy.log 2>&1 ||
      { grep -E "(warning|error):" build/ci/clang-tidy.log; echo "dev.sh: clang-tidy failed" >&2; exit 1; }
    # 3. The rule parser, polish's genes and the robot link's message decoder under libFuzzer,
    #    each for a bounded time.
    cmake --preset fuzz >/dev/null
    cmake --build --preset fuzz -j "$jobs" --target fuzz_rule_parser fuzz_polish_genes \
      fuzz_robot_messages
    mkdir -p build/fuzz/corpus build/fuzz/polish-corpus build/fuzz/robot-corpus
    build/fuzz/tests/fuzz/fuzz_rule_parser -max_total_time="${SAMUEL_FUZZ_SECONDS:-60}" \
      -max_len=4096 build/fuzz/corpus resources/seeds
    build/fuzz/tests/fuzz/fuzz_polish_genes -max_total_time="${SAMUEL_FUZZ_SECONDS:-60}" \
      -max_len=16384 build/fuzz/polish-corpus resources/seeds tests/data/polish
    build/fuzz/tests/fuzz/fuzz_robot_messages -max_total_time="${SAMUEL_FUZZ_SECONDS:-60}" \
      -max_len=4096 build/fuzz/robot-corpus tests/fuzz/robot-corpus
    # 4. AddressSanitizer and UndefinedBehaviorSanitizer over every test; ThreadSanitizer over
    #    the tests that run threads (the learner's parallel evaluation, the GUI's worker).
    cmake --preset asan >/dev/null
    cmake --build --preset asan -j "$jobs"
    ctest --preset asan -j "$jobs"
    cmake --preset tsan >/dev/null
    cmake --build --preset tsan -j "$jobs"
    ctest --preset tsan
    # 5. The checkout as it was.
    if [[ "$(checkout)" != "$before" ]]; then
      echo "dev.sh: the build or the tests wrote into the checkout:" >&2
      diff <(echo "$before") <(checkout) | sed -n 's/^> /  /p' >&2
      exit 1
    fi
    echo "dev.sh test: all passed"
    ;;
  *)
    echo "usage: scripts/dev.sh run|test|build [args]" >&2
    exit 2
    ;;
esac
