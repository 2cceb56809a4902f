#!/usr/bin/env bash
# The C-ABI test suites (tests/ffi.rs, tests/robustness.rs) under valgrind memcheck:
# fails on any memory error and on definite or indirect leaks. The 10⁶-step test is skipped
# (it only repeats doStep; under valgrind it would take minutes).
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v valgrind >/dev/null; then
  if command -v apt-get >/dev/null; then
    (apt-get update -qq && apt-get install -y -qq valgrind) >/dev/null
  else
    echo "valgrind.sh: valgrind is not installed" >&2; exit 1
  fi
fi
bins=$(cargo test --release --test ffi --test robustness --no-run --message-format=json 2>/dev/null \
  | sed -n 's/.*"executable":"\([^"]*\)".*/\1/p')
for b in $bins; do
  echo "valgrind: $(basename "$b")" >&2
  valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect \
    --show-leak-kinds=definite,indirect -q "$b" --skip a_million --test-threads=2 >/dev/null
done
echo "valgrind: no memory errors, no definite or indirect leaks" >&2
