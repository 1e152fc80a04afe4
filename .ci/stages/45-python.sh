#!/usr/bin/env bash
# Python bindings (docs/python.md): build the module (reusing build/ of the
# release stage when it is there), run pytest with Debian's python3 (exit
# code 5, no tests collected, fails like any other), run the examples (figures
# written, not shown), and import the package from the build tree and from an
# install prefix.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
PY=/usr/bin/python3
t0=$SECONDS
if [ ! -f build/CMakeCache.txt ]; then
  cmake -S . -B build $(grep -v '^#' .ci/cmake-options)
else
  cmake -S . -B build -DTRACTION_WITH_PYTHON=ON -DPython_EXECUTABLE=$PY
fi
cmake --build build -j"${JOBS:-2}" --target traction traction_python
export TRACTION_CLI="$PWD/build/traction"

echo "--- pytest"
rc=0
PYTHONPATH="$PWD/build/python" $PY -m pytest -q -p no:cacheprovider python/tests || rc=$?
if [ "$rc" -ne 0 ]; then
  [ "$rc" -eq 5 ] && echo "pytest collected no tests"
  echo "pytest failed (exit code $rc)"
  exit 1
fi

echo "--- examples"
out="$(mktemp -d "${TMPDIR:-/tmp}/traction-py.XXXXXX")"
trap 'rm -rf "$out"' EXIT
export MPLBACKEND=Agg
PYTHONPATH="$PWD/build/python" $PY examples/python/positions_c2c7.py --out "$out/positions" --jobs "${JOBS:-2}"
test -s "$out/positions/c2c7_vs_angle.png" && test -s "$out/positions/c2c7_vs_angle.svg"
PYTHONPATH="$PWD/build/python" $PY examples/python/fit_parameter.py --out "$out/fit"

echo "--- import from the build tree and from an install prefix"
check='import traction; print(traction.run_trial(model="model2", device="inclined", angle_deg=30, force_n=148).c2c7.posterior_mm)'
(cd "$out" && PYTHONPATH="$OLDPWD/build/python" $PY -c "$check")
cmake --install build --prefix "$out/prefix" >"$out/install.log"
site="$out/prefix/lib/python3/dist-packages"
test -f "$site/traction/__init__.py" || { echo "the package is not installed in $site"; exit 1; }
# The package imported must be the installed one.
(cd "$out" && env -u TRACTION_MODEL_PATH PYTHONPATH="$site" $PY -c \
  "import traction, os; assert traction.__file__.startswith(os.environ['PYTHONPATH']), traction.__file__; $check")
echo "python stage: $((SECONDS - t0)) s"
