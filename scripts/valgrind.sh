#!/usr/bin/env bash
# The C-ABI test suites (tests/ffi.rs, tests/robustness.rs, tests/hardening.rs, FMI 3.0's
# tests/fmi3_abi.rs, the test families of fixtures/fmi_testkit on the station, the hull and
# the quarter car, and TrackedHull's hull/fmu/tests/abi.rs) under
# valgrind memcheck (the fuzzing corpus runs under AddressSanitizer in cargo fuzz): fails on any
# memory error and on definite or indirect leaks. The 10⁶-step test and the two longest
# hardening runs are skipped (they only repeat doStep; under valgrind they take minutes).
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v valgrind >/dev/null; then
  if command -v apt-get >/dev/null; then
    (apt-get update -qq && apt-get install -y -qq valgrind) >/dev/null
  else
    echo "valgrind.sh: valgrind is not installed" >&2; exit 1
  fi
fi
bins=$( (cargo test --release --test ffi --test robustness --test hardening --test fmi3_abi --test families --no-run --message-format=json 2>/dev/null
        cargo test --release -p tracked_hull_fmu --test abi --test families --no-run --message-format=json 2>/dev/null
        cargo test --release -p quarter_car --test families --no-run --message-format=json 2>/dev/null) \
  | sed -n 's/.*"executable":"\([^"]*\)".*/\1/p')
for b in $bins; do
  echo "valgrind: $(basename "$b")" >&2
  valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect \
    --show-leak-kinds=definite,indirect -q "$b" --skip a_million --skip exhausts_the_budget --skip a_thousand_seconds --skip too_tight --test-threads=2 >/dev/null
done
echo "valgrind: no memory errors, no definite or indirect leaks" >&2
