#!/usr/bin/env bash
# Builds OpenModelica's OMSimulator, an FMI and SSP engine, from its sources at the commits the
# vehicle's SSP is tested against, into .omsimulator/install/ (untracked):
#   .omsimulator/install/bin/OMSimulator                   the command line
#   .omsimulator/install/lib/x86_64-linux-gnu/OMSimulator/ the Python binding (PYTHONPATH=.omsimulator/install/lib/x86_64-linux-gnu)
#
#   bash scripts/build_omsimulator.sh [SOURCE [THIRDPARTY]]
#
# SOURCE and THIRDPARTY are git repositories, a URL or a local clone, of
# OpenModelica/OMSimulator and of its submodule OpenModelica/OMSimulator-3rdParty (default:
# GitHub, or $OMSIMULATOR_SOURCE and $OMSIMULATOR_3RDPARTY). The GUI, the pip package and
# OMSimulator's own test suite are off. cmake comes from PyPI into the project's .venv
# (bash scripts/setup.sh first); a C++17 compiler is needed. 2 to 5 minutes on 2 cores.
# The tests that need OMSimulator (tests/test_omsimulator.py) find it there, or at
# $OMSIMULATOR (the command) and $OMSIMULATOR_PYTHONPATH, and say they skip elsewhere.
set -euo pipefail
OMS_COMMIT=acb56d9d9c8ecbe4408fcee0f2a548daf3d7573b
THIRDPARTY_COMMIT=1168b8e255c1d57563a5f90ae31df2ba62f3c676
SOURCE=${1:-${OMSIMULATOR_SOURCE:-https://github.com/OpenModelica/OMSimulator.git}}
THIRDPARTY=${2:-${OMSIMULATOR_3RDPARTY:-https://github.com/OpenModelica/OMSimulator-3rdParty.git}}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
WORK=$ROOT/.omsimulator
mkdir -p "$WORK"
if [ ! -d "$WORK/src/.git" ]; then
  git clone -q --no-checkout "$SOURCE" "$WORK/src"
fi
# without OMSimulator's test suite (its FMUs and result files are not needed to build)
git -C "$WORK/src" config core.sparseCheckout true
printf '/*\n!/testsuite/\n' >"$WORK/src/.git/info/sparse-checkout"
git -C "$WORK/src" checkout -q --force "$OMS_COMMIT"
if [ ! -d "$WORK/src/3rdParty/.git" ]; then
  rm -rf "$WORK/src/3rdParty"
  git clone -q --no-checkout "$THIRDPARTY" "$WORK/src/3rdParty"
fi
git -C "$WORK/src/3rdParty" checkout -q --force "$THIRDPARTY_COMMIT"
# cmake from PyPI (fmpy already brings one into the project's .venv); OMSimulator's third-party
# libraries declare minimum versions that cmake 4 no longer accepts by themselves
[ -x "$ROOT/.venv/bin/cmake" ] || "$ROOT/.venv/bin/pip" install --quiet --disable-pip-version-check "cmake>=4.0.3"
CMAKE=$ROOT/.venv/bin/cmake
export CMAKE_POLICY_VERSION_MINIMUM=3.5
"$CMAKE" -S "$WORK/src" -B "$WORK/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$WORK/install" \
  -DOMS_ENABLE_OMSimulatorGui=OFF -DOMS_ENABLE_PIP=OFF -DOMS_ENABLE_TESTSUITE=OFF >"$WORK/configure.log" 2>&1 \
  || { tail -30 "$WORK/configure.log"; exit 1; }
"$CMAKE" --build "$WORK/build" --target install --parallel "$(nproc)" >"$WORK/build.log" 2>&1 || { tail -30 "$WORK/build.log"; exit 1; }
# the SSP schemas, where OMSimulator looks for them to validate what it loads (its install
# leaves them out)
mkdir -p "$WORK/install/share/OMSimulator"
cp -r "$WORK/src/schema" "$WORK/install/share/OMSimulator/"
"$WORK/install/bin/OMSimulator" --version
