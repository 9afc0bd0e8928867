"""Evaluates kanegen's generated SymPy modules (generated/sympy/<model>.py)
at given points, for tests/tests/sympy.rs.

Usage: sympy_eval.py ROOT REQUEST.json > RESULT.json
REQUEST: {"models": {model: {"points": [{group: [values]}], "symbolic": bool}}}
RESULT:  {model: {"points": [{kernel: [row-major values]}],
                  "symbolic": {kernel: [row-major values at the first point]}}}

Values are evaluated through `equations(values)` with 30-digit sympy.Float
arguments (SymPy's arithmetic, the module's construction). With "symbolic",
the module's symbolic matrices (`equations()`) are also built, checked to
depend only on the module's symbols, and evaluated at the first point
through `sympy.lambdify` (cse) in mpmath at 30 digits. Non-finite as null.
"""
import importlib.util
import json
import math
import os
import sys

sys.dont_write_bytecode = True

import mpmath  # noqa: E402
import sympy as sp  # noqa: E402

DIGITS = 30


def load(root, model):
    path = os.path.join(root, "generated", "sympy", model + ".py")
    spec = importlib.util.spec_from_file_location("kanegen_sympy_" + model, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def flat(matrix):
    out = []
    for i in range(matrix.rows):
        for j in range(matrix.cols):
            x = complex(matrix[i, j])
            v = x.real if x.imag == 0 else float("nan")
            out.append(v if math.isfinite(v) else None)
    return out


def main():
    root, request = sys.argv[1], sys.argv[2]
    with open(request) as fh:
        req = json.load(fh)
    mpmath.mp.dps = DIGITS
    result = {}
    for model, job in req["models"].items():
        mod = load(root, model)
        points = []
        for point in job["points"]:
            values = {
                g: [sp.Float(repr(float(x)), DIGITS) for x in point[g]] for g in mod.ARGUMENTS
            }
            eq = mod.equations(values)
            points.append({k: flat(m) for k, m in eq.items()})
        out = {"points": points}
        if job.get("symbolic") and job["points"]:
            syms = mod.symbols()
            eq = mod.equations()
            allowed = {x for g in syms.values() for x in g}
            symbolic = {}
            args = [x for g in mod.ARGUMENTS for x in syms[g]]
            first = job["points"][0]
            at = [mpmath.mpf(repr(float(x))) for g in mod.ARGUMENTS for x in first[g]]
            for k, m in eq.items():
                extra = m.free_symbols - allowed
                if extra:
                    raise SystemExit(f"{model}.{k}: unexpected symbols {extra}")
                f = sp.lambdify(args, m, modules="mpmath", cse=True)
                symbolic[k] = flat(sp.Matrix(f(*at)))
            out["symbolic"] = symbolic
        result[model] = out
    json.dump(result, sys.stdout)


if __name__ == "__main__":
    main()
