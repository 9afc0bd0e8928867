#!/usr/bin/env bash
# Creates the peers' Python environment: a venv (default benches/peers/.venv,
# or $KANEGEN_PEERS_VENV) with SymPy, CasADi, wrenfold, SymForce and
# Pinocchio (`pin`, whose wheel ships the C++ headers and
# libpinocchio_default the C++ ABA benchmark builds against; Eigen's headers
# from `cmeel-eigen`) from PyPI.
# Idempotent: an existing venv that already imports all of them is kept.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
venv="${KANEGEN_PEERS_VENV:-$here/.venv}"
py="${PYTHON:-python3}"
if [ -x "$venv/bin/python" ] && "$venv/bin/python" -c 'import sympy, casadi, wrenfold, symforce, pinocchio, os, sys, sysconfig
eigen = os.path.join(sysconfig.get_paths()["purelib"], "cmeel.prefix/include/eigen3/Eigen/Dense")
sys.exit(not os.path.exists(eigen))' 2>/dev/null; then
  echo "peers venv ready: $venv"
  exit 0
fi
"$py" -m venv "$venv"
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check --upgrade pip
# versions pinned so that the committed peer sources and BENCHMARKS.md are reproducible
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check \
  "sympy==1.14.0" "casadi==3.8.2" "wrenfold==0.5.3" "symforce==0.12.0" "pin==4.1.0" "cmeel-eigen==3.4.1"
"$venv/bin/python" -c 'import sympy, casadi, wrenfold, symforce, pinocchio
print("peers venv ready: sympy", sympy.__version__, "casadi", casadi.__version__,
      "wrenfold", wrenfold.__version__, "symforce", symforce.__version__, "pinocchio", pinocchio.__version__)'
