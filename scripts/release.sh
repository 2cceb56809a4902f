#!/usr/bin/env bash
# The multi-platform release (docs/platforms.md), installing what it needs:
#   dist/TrackedStation.fmu        binaries/linux64 (x86_64, glibc >= 2.17) and binaries/win64
#   dist/TrackedStation-fmi3.fmu   FMI 3.0: the same binaries (x86_64-linux, x86_64-windows) and
#                                  aarch64-linux, a folder FMI 2.0 does not have
#   dist/TrackedHull.fmu           the same platforms as TrackedStation.fmu
#   dist/TrackedHull-fmi3.fmu      FMI 3.0: the same platforms as TrackedStation-fmi3.fmu
#   dist/debug/                    their debug information
#   dist/aarch64-linux/            an aarch64 Linux build, for the cross-platform tests only
#
#   bash scripts/release.sh             install the tools if missing, build, package
#   bash scripts/release.sh --install   only install the tools
#   bash scripts/release.sh --test      build, package, then the Rust test suites under Wine
#                                       (win64) and qemu-user (aarch64)
#   bash scripts/release.sh --have-tools   exit status 0 when every tool is installed
# The bit-identity comparison is tests/test_platforms.py (pytest), which scripts/test.sh runs.
#
# Toolchains: linux64 is built with this machine's Rust and cargo-zigbuild (zig links against
# glibc 2.17); win64 and aarch64 with Debian's rustc-web/cargo-web and the standard library
# built from rust-web-src (-Zbuild-std), linked by mingw-w64 and aarch64-linux-gnu-gcc.
set -euo pipefail
cd "$(dirname "$0")/.."

RUST_WEB=1.96.0+dfsg1-1~deb12u2
ZIGBUILD=0.25.0
APT_PACKAGES=(rustc-web="$RUST_WEB" cargo-web="$RUST_WEB" rust-web-src="$RUST_WEB"
  gcc-mingw-w64-x86-64 binutils-mingw-w64-x86-64 wine wine64 qemu-user gcc-aarch64-linux-gnu libc6-dev-arm64-cross)
WIN_TARGET=x86_64-win7-windows-gnu
ARM_TARGET=aarch64-unknown-linux-gnu
CROSS_DIR=target/cross
mode=${1:-build}

say() { echo "release: $*" >&2; }

install_tools() {
  local missing=()
  for p in "${APT_PACKAGES[@]}"; do
    local name=${p%%=*} want=${p#*=}
    local have
    have=$(dpkg-query -W -f='${Version}' "$name" 2>/dev/null || true)
    if [ -z "$have" ] || { [ "$want" != "$p" ] && [ "$have" != "$want" ]; }; then missing+=("$p"); fi
  done
  if [ ${#missing[@]} -gt 0 ]; then
    say "installing ${missing[*]%%=*} (apt-get)"
    local sudo=; [ "$(id -u)" = 0 ] || sudo=sudo
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  fi
  if ! cargo-zigbuild --version 2>/dev/null | grep -q "$ZIGBUILD"; then
    say "installing cargo-zigbuild $ZIGBUILD (crates.io)"
    cargo install --quiet --locked cargo-zigbuild --version "$ZIGBUILD"
  fi
  bash scripts/setup.sh --no-fmu
  stamp=.venv/.release-$(sha256sum requirements-release.txt | cut -c1-16)
  if [ ! -f "$stamp" ]; then
    say "installing zig (PyPI: ziglang) into .venv"
    .venv/bin/python -m pip install --quiet --disable-pip-version-check -r requirements-release.txt
    rm -f .venv/.release-*
    touch "$stamp"
  fi
  # a Wine prefix of the project's own, made once (wineboot takes some seconds)
  export WINEPREFIX=$PWD/out/wineprefix WINEDEBUG=-all
  if [ ! -f "$WINEPREFIX/system.reg" ]; then
    say "creating the Wine prefix out/wineprefix"
    mkdir -p "$WINEPREFIX"
    wineboot --init >/dev/null 2>&1 || true
  fi
}

# Debian's toolchain, with the standard library built for the target from its sources
cross() {
  local target=$1; shift
  env RUSTC=/usr/bin/rustc RUSTDOC=/usr/bin/rustdoc RUSTC_BOOTSTRAP=1 RUSTFLAGS= \
    CARGO_TARGET_X86_64_WIN7_WINDOWS_GNU_LINKER=x86_64-w64-mingw32-gcc \
    CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER=aarch64-linux-gnu-gcc \
    CARGO_TARGET_X86_64_WIN7_WINDOWS_GNU_RUNNER=wine \
    CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_RUNNER="qemu-aarch64 -L /usr/aarch64-linux-gnu" \
    WINEPREFIX="$PWD/out/wineprefix" WINEDEBUG=-all \
    /usr/bin/cargo "$1" -Zbuild-std=std,panic_unwind --target "$target" --target-dir "$CROSS_DIR" "${@:2}"
}

build() {
  say "linux64: cargo zigbuild against glibc 2.17"
  PATH="$PWD/.venv/bin:$PATH" cargo zigbuild --quiet --release --lib -p tracked_station -p tracked_hull_fmu \
    --target x86_64-unknown-linux-gnu.2.17 --target-dir target/portable
  say "win64: $WIN_TARGET with mingw-w64"
  cross "$WIN_TARGET" build --quiet --release --lib -p tracked_station -p tracked_hull_fmu
  say "aarch64 Linux: $ARM_TARGET (the FMI 3.0 FMU, and the tests)"
  cross "$ARM_TARGET" build --quiet --release --lib -p tracked_station -p tracked_hull_fmu
  mkdir -p dist/aarch64-linux
  aarch64-linux-gnu-objcopy --strip-all "$CROSS_DIR/$ARM_TARGET/release/libtracked_station.so" dist/aarch64-linux/TrackedStation.so
  aarch64-linux-gnu-objcopy --strip-all "$CROSS_DIR/$ARM_TARGET/release/libtracked_hull_fmu.so" dist/aarch64-linux/TrackedHull.so
  local portable=target/portable/x86_64-unknown-linux-gnu/release
  cargo run --release --quiet -p build_fmu -- \
    --binary linux64="$portable/libtracked_station.so" \
    --binary win64="$CROSS_DIR/$WIN_TARGET/release/tracked_station.dll" \
    --binary aarch64-linux="$CROSS_DIR/$ARM_TARGET/release/libtracked_station.so" \
    --binary TrackedHull:linux64="$portable/libtracked_hull_fmu.so" \
    --binary TrackedHull:win64="$CROSS_DIR/$WIN_TARGET/release/tracked_hull_fmu.dll" \
    --binary TrackedHull:aarch64-linux="$CROSS_DIR/$ARM_TARGET/release/libtracked_hull_fmu.so"
}

# The Rust suites of the model crate and the core on each foreign platform. The deterministic fuzzers (the station's and the hull's) run a tenth of their executions and the corpus replays one
# input in 40 there (emulation is slow); valgrind stays native.
cross_tests() {
  # One Wine server for all the test processes. Left to itself the server exits a few
  # seconds after its last client, and a test binary that connects just then dies before it
  # runs anything ("wine client error:0: recvmsg: Connection reset by peer"; seen in CI).
  # The server is made persistent, and Wine's helper processes are started here with
  # /dev/null as their output, so that they do not hold the test command's pipes open.
  local server
  server=$(command -v wineserver || echo /usr/lib/wine/wineserver)
  "$server" -p </dev/null >/dev/null 2>&1
  wine cmd /c exit </dev/null >/dev/null 2>&1 || true
  # shellcheck disable=SC2064  # the path is expanded now, while it is in scope
  trap "'$server' -k 2>/dev/null || true" EXIT
  for target in "$WIN_TARGET" "$ARM_TARGET"; do
    say "cargo test on $target (runner: $([ "$target" = "$WIN_TARGET" ] && echo wine || echo qemu-aarch64))"
    FUZZ_ITERATIONS=300 FUZZ_CORPUS_EVERY=40 cross "$target" test --quiet --release -p tracked_station
    FUZZ_ITERATIONS=300 FUZZ_CORPUS_EVERY=40 cross "$target" test --quiet --release -p fmu_common -p tracked_hull -p tracked_hull_fmu
  done
}

# true when every tool is there (nothing installed)
have_tools() {
  for p in "${APT_PACKAGES[@]}"; do dpkg-query -W -f='${Status}' "${p%%=*}" 2>/dev/null | grep -q 'install ok installed' || return 1; done
  cargo-zigbuild --version 2>/dev/null | grep -q "$ZIGBUILD" || return 1
}

case "$mode" in
  --have-tools) have_tools ;;
  --install) install_tools ;;
  build) install_tools; build ;;
  --test) install_tools; build; cross_tests ;;
  *) echo "usage: bash scripts/release.sh [--install | --test | --have-tools]" >&2; exit 2 ;;
esac
