#!/usr/bin/env bash
# Regenerates the committed peer sources (gen/sympy/*.rs, gen/casadi/*.c)
# and the figures (gen/figures.json: SymPy derivation times, op counts after
# sympy.cse, CasADi instruction counts) from a fresh clone: creates the venv
# if needed (setup.sh), then runs derive.py. Takes about two minutes on the
# development machine (2 cores), most of it SymPy's KanesMethod for n = 13…24.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
"$here/setup.sh"
venv="${KANEGEN_PEERS_VENV:-$here/.venv}"
rm -rf "$here/gen/sympy" "$here/gen/casadi" "$here/gen/wrenfold" "$here/gen/symforce" "$here/gen/symforce_unpatched"
"$venv/bin/python" "$here/derive.py" "$@"
