#!/usr/bin/env python3
"""The peers of kanegen, derived the way a SymPy or CasADi user would.

For every system (the planar n-link pendulum on a cart, n = 1..24, the same
system as `models/src/nlink.rs`; the seed 000 morphing glide aircraft, the
same system as `models/src/mga.rs` and `docs/mga-model.md`):

1. derive M and f of M u' = f with `sympy.physics.mechanics.KanesMethod`,
   each derivation in a fresh interpreter, timed;
2. `sympy.cse` the outputs, count operations (`sympy.count_ops`) and print
   them as Rust functions with kanegen's argument layout
   `(t, q, u, params, specified, inputs)`: `gen/sympy/<model>.rs`;
3. build CasADi SX functions for M and f from the same expressions (equal
   subexpressions shared, then `casadi.cse`), record `n_instructions()`, and
   generate C with CasADi's `CodeGenerator`: `gen/casadi/<model>.c`.

Figures go to `gen/figures.json`. Run `./setup.sh` first, then
`.venv/bin/python derive.py` (or `./regenerate.sh`).

Usage: derive.py [--quick] [--out DIR]
       (--quick: n = 1..4 and the MGA only, a smoke test; --out: write there
       instead of gen/; a --quick run without --out writes no figures)
       derive.py --one SYSTEM ARG   (internal: one derivation, JSON on stdout)
"""

import json
import os
import platform
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
# where the sources and figures go (derive.py --out DIR; inherited by the
# one-derivation child processes through the environment)
GEN = os.environ.get("KANEGEN_PEERS_OUT") or os.path.join(HERE, "gen")

# n of the family whose kernels are printed, compiled and timed (every
# n = 1..24 is derived and counted)
KERNEL_NS = [1, 2, 4, 8, 12, 16, 24]
ALL_NS = list(range(1, 25))

# the MGA's geometry (docs/mga-model.md), baked by kanegen's `mga`
MGA_GEOMETRY = [("eta", 0.7), ("H", 0.3), ("L_in", 0.9), ("L_out", 1.5968)]


# --------------------------------------------------------------------------
# derivations (imported lazily so that --one times only the derivation)


def nlink(n):
    """The n-link pendulum on a cart, exactly as models/src/nlink.rs."""
    import sympy as sm
    import sympy.physics.mechanics as me

    t = me.dynamicsymbols._t
    x, ux = me.dynamicsymbols("x ux")
    q = me.dynamicsymbols(f"q1:{n + 1}")
    u = me.dynamicsymbols(f"u1:{n + 1}")
    m0, m, l, g, F = sm.symbols("m0 m l g F")
    N = me.ReferenceFrame("N")
    O = me.Point("O")
    O.set_vel(N, 0)
    C = O.locatenew("C", x * N.x)
    C.set_vel(N, ux * N.x)
    bodies = [me.Particle("cart", C, m0)]
    loads = [(C, F * N.x - m0 * g * N.y)]
    prev = C
    for i in range(n):
        A = N.orientnew(f"A{i + 1}", "Axis", [q[i], N.z])
        A.set_ang_vel(N, u[i] * N.z)
        P = prev.locatenew(f"P{i + 1}", -l * A.y)
        P.v2pt_theory(prev, N, A)
        bodies.append(me.Particle(f"bob{i + 1}", P, m))
        loads.append((P, -m * g * N.y))
        prev = P
    kd = [x.diff(t) - ux] + [q[i].diff(t) - u[i] for i in range(n)]
    km = me.KanesMethod(N, q_ind=[x] + list(q), u_ind=[ux] + list(u), kd_eqs=kd)
    km.kanes_equations(bodies, loads)
    M, f = km.mass_matrix, km.forcing
    kdd = km.kindiffdict()
    qd = [kdd[c.diff(t)] for c in [x] + list(q)]
    layout = {
        "q": [x] + list(q),
        "u": [ux] + list(u),
        "params": [m0, m, l, g],
        "specified": [],
        "inputs": [F],
    }
    return M, f, qd, layout


def mga():
    """The seed 000 MGA, exactly as models/src/mga.rs (geometry symbolic)."""
    import sympy as sm
    import sympy.physics.mechanics as me

    t = me.dynamicsymbols._t
    X, Y_, Z = me.dynamicsymbols("x y z")
    theta, psi, phi = me.dynamicsymbols("theta psi phi")
    u, v, w, p, q, r = me.dynamicsymbols("u v w p q r")
    deltas = me.dynamicsymbols("Delta1:5")
    M_F, M_W, Ix, Iy, Iz, I1, I2, I3, g = sm.symbols("M_F M_W Ix Iy Iz I1 I2 I3 g")
    eta, H, L_in, L_out = sm.symbols("eta H L_in L_out")
    D, L, Y, Mx, My, Mz = sm.symbols("D L Y Mx My Mz")

    N = me.ReferenceFrame("N")
    O = me.Point("O")
    O.set_vel(N, 0)
    B = N.orientnew("B", "Body", [theta, psi, phi], "ZYX")
    B.set_ang_vel(N, p * B.x + q * B.y + r * B.z)
    WL = B.orientnew("WL", "Axis", [eta, B.y])
    WR = B.orientnew("WR", "Axis", [-eta, B.y])
    O1 = O.locatenew("O1", X * N.x + Y_ * N.y + Z * N.z)
    O1.set_vel(N, u * B.x + v * B.y + w * B.z)
    d1, d2, d3, d4 = deltas
    offsets = {
        "CL1": H * B.x - (L_in + d1) * WL.z,
        "CL2": H * B.x - (L_out + d1 + d2) * WL.z,
        "CR1": H * B.x + (L_in + d3) * WR.z,
        "CR2": H * B.x + (L_out + d3 + d4) * WR.z,
    }
    pts = {}
    for name, off in offsets.items():
        P = O1.locatenew(name, off)
        P.set_vel(B, off.dt(B))
        P.v1pt_theory(O1, N, B)
        pts[name] = P
    bodies = [me.RigidBody("fuselage", O1, B, M_F, (me.inertia(B, Ix, Iy, Iz), O1))]
    for name, frame in [("CL1", WL), ("CL2", WL), ("CR1", WR), ("CR2", WR)]:
        P = pts[name]
        bodies.append(me.RigidBody("W" + name[1:], P, frame, M_W, (me.inertia(frame, I1, I2, I3), P)))
    alpha = sm.atan2(-v, u)
    beta = sm.atan2(w, sm.sqrt(u**2 + v**2))
    ca_, sa = sm.cos(alpha), sm.sin(alpha)
    cb, sb = sm.cos(beta), sm.sin(beta)
    aero = (
        D * (-cb * ca_ * B.x + cb * sa * B.y - sb * B.z)
        + L * (sa * B.x + ca_ * B.y)
        + Y * (-sb * ca_ * B.x + sb * sa * B.y + cb * B.z)
    )
    loads = [(O1, aero - M_F * g * N.y), (B, Mx * B.x + My * B.y + Mz * B.z)]
    for name in ["CL1", "CL2", "CR1", "CR2"]:
        loads.append((pts[name], -M_W * g * N.y))
    vel = O1.vel(N)
    kd = [
        X.diff(t) - vel.dot(N.x),
        Y_.diff(t) - vel.dot(N.y),
        Z.diff(t) - vel.dot(N.z),
        theta.diff(t) - (q * sm.sin(phi) + r * sm.cos(phi)) / sm.cos(psi),
        psi.diff(t) - (q * sm.cos(phi) - r * sm.sin(phi)),
        phi.diff(t) - (p + sm.tan(psi) * (q * sm.sin(phi) + r * sm.cos(phi))),
    ]
    km = me.KanesMethod(
        N, q_ind=[X, Y_, Z, theta, psi, phi], u_ind=[u, v, w, p, q, r], kd_eqs=kd
    )
    km.kanes_equations(bodies, loads)
    M, f = km.mass_matrix, km.forcing
    kdd = km.kindiffdict()
    qd = [kdd[c.diff(t)] for c in [X, Y_, Z, theta, psi, phi]]
    specified = []
    for d in deltas:
        specified += [d, d.diff(t), d.diff(t, 2)]
    layout = {
        "q": [X, Y_, Z, theta, psi, phi],
        "u": [u, v, w, p, q, r],
        "params": [M_F, M_W, Ix, Iy, Iz, I1, I2, I3, g, eta, H, L_in, L_out],
        "specified": specified,
        "inputs": [D, L, Y, Mx, My, Mz],
    }
    return M, f, qd, layout


# --------------------------------------------------------------------------
# one derivation in this (fresh) process: time it, cse, print, CasADi


def rust_printer():
    import sympy as sm
    from sympy.printing.rust import RustCodePrinter

    class Printer(RustCodePrinter):
        def _print_Integer(self, expr, _type=False):
            return "%d_f64" % expr.p

        def _print_Rational(self, expr):
            return "(%d_f64/%d_f64)" % (expr.p, expr.q)

        def _print_Float(self, expr):
            return repr(float(expr)) + "_f64"

        def _print_Pow(self, expr):
            b, e = expr.base, expr.exp
            base = self._print(b)
            if not (b.is_Symbol or b.is_Function):
                base = "(%s)" % base
            if e == -1:
                return "%s.recip()" % base
            if e.is_Integer:
                return "%s.powi(%d)" % (base, int(e))
            if e == sm.Rational(1, 2):
                return "%s.sqrt()" % base
            if e == sm.Rational(-1, 2):
                return "%s.sqrt().recip()" % base
            return "%s.powf(%s)" % (base, self._print(sm.Float(e)))

    return Printer({"full_prec": True})


ARGS = ["q", "u", "params", "specified", "inputs"]
PREFIX = {"q": "q", "u": "u", "params": "p", "specified": "s", "inputs": "i"}


def plain_symbols(layout):
    """Map every dynamicsymbol (and derivative) and symbol of the layout to
    a plain symbol named after its argument position, e.g. q_3."""
    import sympy as sm

    mapping = {}
    plain = {}
    for arg in ARGS:
        plain[arg] = []
        for k, s in enumerate(layout[arg]):
            ps = sm.Symbol(f"{PREFIX[arg]}_{k}")
            mapping[s] = ps
            plain[arg].append(ps)
    return mapping, plain


def one(system, arg):
    import sympy as sm
    import sympy.physics.mechanics as me

    sys.setrecursionlimit(1_000_000)
    t0 = time.perf_counter()
    if system == "nlink":
        n = int(arg)
        M, f, qd, layout = nlink(n)
        name = f"nlink_cart_{n}"
    else:
        M, f, qd, layout = mga()
        name = "mga" if arg == "baked" else "mga_runtime"
    derive = time.perf_counter() - t0

    mapping, plain = plain_symbols(layout)
    # derivatives first, so that Δ'' is not read as (Δ)''
    order = sorted(mapping.items(), key=lambda kv: -len(str(kv[0])))
    t1 = time.perf_counter()
    M = me.msubs(M, dict(order))
    f = me.msubs(f, dict(order))
    qd = [me.msubs(e, dict(order)) for e in qd]
    if system == "mga" and arg == "baked":
        geo = {sm.Symbol(f"p_{9 + k}"): sm.Float(v) for k, (_, v) in enumerate(MGA_GEOMETRY)}
        M = M.xreplace(geo)
        f = f.xreplace(geo)
        qd = [e.xreplace(geo) for e in qd]
        plain["params"] = plain["params"][:9]
        layout["params"] = layout["params"][:9]
    left = me.find_dynamicsymbols(M) | me.find_dynamicsymbols(f)
    if left:
        raise SystemExit(f"{name}: dynamicsymbols left after substitution: {left}")
    substitute = time.perf_counter() - t1

    # row-major M, then f
    outputs = {
        "mass_matrix": [M[i, j] for i in range(M.shape[0]) for j in range(M.shape[1])],
        "forcing": list(f),
        # the kinematic equations, for the peers' full right-hand side
        "qdot": qd,
    }
    n_u = len(layout["u"])
    lengths = {a: len(layout[a]) for a in ARGS}

    # sympy.cse, op counts, Rust
    printer = rust_printer()
    cse = {}
    rust_fns = []
    for kernel, exprs in outputs.items():
        t2 = time.perf_counter()
        reps, reduced = sm.cse(exprs)
        cse_time = time.perf_counter() - t2
        ops = sum(sm.count_ops(e) for _, e in reps) + sum(sm.count_ops(e) for e in reduced)
        raw = sum(sm.count_ops(e) for e in exprs)
        cse[kernel] = {"cse_s": cse_time, "ops_after_cse": int(ops), "ops_before_cse": int(raw)}
        rust_fns.append(rust_function(kernel, plain, lengths, n_u, reps, reduced, printer))

    # CasADi
    import casadi as ca

    t3 = time.perf_counter()
    sx_args = {"t": ca.SX.sym("t")}
    for a in ARGS:
        sx_args[a] = ca.SX.sym(a, lengths[a])
    symmap = {}
    for a in ARGS:
        for k, ps in enumerate(plain[a]):
            symmap[ps] = sx_args[a][k]
    conv = Converter(symmap)
    arglist = [sx_args["t"]] + [sx_args[a] for a in ARGS]
    argnames = ["t"] + ARGS
    functions = []
    casadi = {}
    for kernel, exprs in outputs.items():
        vals = [conv(e) for e in exprs]
        out = ca.vertcat(*vals)
        if kernel == "mass_matrix":
            # column-major n×n of Mᵀ = row-major M, dense
            out = ca.reshape(out, n_u, n_u)
        out = ca.cse(ca.densify(out))
        fun = ca.Function(f"{name}_{kernel}", arglist, [out], argnames, [kernel])
        functions.append(fun)
        arith = sum(
            1
            for k in range(fun.n_instructions())
            if fun.instruction_id(k) not in (ca.OP_INPUT, ca.OP_OUTPUT, ca.OP_CONST)
        )
        casadi[kernel] = {"n_instructions": int(fun.n_instructions()), "arithmetic": int(arith)}
    build_sx = time.perf_counter() - t3
    t4 = time.perf_counter()
    os.makedirs(os.path.join(GEN, "casadi"), exist_ok=True)
    cg = ca.CodeGenerator(f"{name}.c", {"with_header": False, "casadi_real": "double",
                                         "casadi_int": "long long int"})
    for fun in functions:
        cg.add(fun)
    cwd = os.getcwd()
    os.chdir(os.path.join(GEN, "casadi"))
    try:
        cg.generate()
    finally:
        os.chdir(cwd)
    codegen = time.perf_counter() - t4

    t5 = time.perf_counter()
    wrenfold_ops = wrenfold_rust(name, outputs, plain, lengths, n_u)
    wrenfold_s = time.perf_counter() - t5
    t6 = time.perf_counter()
    symforce_ops = symforce_rust(name, outputs, plain, lengths, n_u, True, "symforce")
    symforce_s = time.perf_counter() - t6
    if name == "mga":
        # the released printer, to show (tests/agree.rs) what the patch fixes
        symforce_rust(name, outputs, plain, lengths, n_u, False, "symforce_unpatched")

    os.makedirs(os.path.join(GEN, "sympy"), exist_ok=True)
    header = (
        f"// @generated by benches/peers/derive.py (SymPy {sm.__version__}: KanesMethod,\n"
        f"// sympy.cse, a Rust printer): the peer's `{name}`. Do not edit: run\n"
        f"// benches/peers/regenerate.sh.\n"
    )
    with open(os.path.join(GEN, "sympy", f"{name}.rs"), "w") as fh:
        fh.write(header + "\n".join(rust_fns))
    print(json.dumps({
        "model": name,
        "derive_s": derive,
        "substitute_s": substitute,
        "sympy": cse,
        "casadi": casadi,
        "casadi_build_sx_s": build_sx,
        "casadi_codegen_s": codegen,
        "wrenfold": {"ops": wrenfold_ops, "codegen_s": wrenfold_s},
        "symforce": {"ops": symforce_ops, "codegen_s": symforce_s},
        "lengths": lengths,
    }))


def rust_function(kernel, plain, lengths, n_u, reps, reduced, printer):
    used = set()
    for _, e in reps:
        used |= e.free_symbols
    for e in reduced:
        used |= e.free_symbols
    lines = []
    params = ["_t: f64"]
    for a in ARGS:
        names = [str(s) if s in used else "_" for s in plain[a]]
        if any(n != "_" for n in names):
            params.append(f"{a}: &[f64; {lengths[a]}]")
            lines.append(f"    let [{', '.join(names)}] = *{a};")
        else:
            params.append(f"_{a}: &[f64; {lengths[a]}]")
    for s, e in reps:
        lines.append(f"    let {s} = {printer.doprint(e)};")
    vals = [printer.doprint(e) for e in reduced]
    if kernel == "mass_matrix":
        rows = [", ".join(vals[i * n_u:(i + 1) * n_u]) for i in range(n_u)]
        ret = f"[[f64; {n_u}]; {n_u}]"
        body = "    [\n" + "".join(f"        [{r}],\n" for r in rows) + "    ]"
    else:
        ret = f"[f64; {len(vals)}]"
        body = "    [\n" + "".join(f"        {v},\n" for v in vals) + "    ]"
    return (
        f"#[allow(unused_parens, clippy::all)]\n#[inline(never)]\n"
        f"pub fn {kernel}({', '.join(params)}) -> {ret} {{\n"
        + "\n".join(lines) + ("\n" if lines else "") + body + "\n}\n"
    )


# --------------------------------------------------------------------------
# wrenfold and SymForce: Rust from the same SymPy M, f, q̇
#
# Each generated file holds the tool's own output verbatim in `mod
# generated`, then adapters with the harness layout `(t, q, u, params,
# specified, inputs)` that wrap the arguments in the types the tool's code
# takes and return plain arrays (row-major M), like the SymPy printer's.
# Arguments of length 0 (the n-link's `specified`) and `t` are not passed
# to the tool.


def harness_params(lengths, used):
    params = ["_t: f64"]
    for a in ARGS:
        name = a if a in used else f"_{a}"
        params.append(f"{name}: &[f64; {lengths[a]}]")
    return ", ".join(params)


def adapter_return(kernel, lengths, n_u):
    if kernel == "mass_matrix":
        return f"[[f64; {n_u}]; {n_u}]"
    return f"[f64; {n_u if kernel != 'qdot' else lengths['q']}]"


def wrenfold_rust(name, outputs, plain, lengths, n_u):
    """wrenfold: `sympy_conversion.from_sympy`, one `FunctionDescription` per
    kernel (the arguments as column vectors), `transpile` with wrenfold's
    default `OptimizationParams` (its CSE and factorisation), printed by
    `RustGenerator`. The output calls `wrenfold_traits::{Span2D,
    OutputSpan2D}`; `src/lib.rs` implements them for the harness's arrays."""
    import re

    import pywrenfold.gen as wgen
    import wrenfold as wf
    from wrenfold import sym, sympy_conversion, type_info

    args = [a for a in ARGS if lengths[a] > 0]
    fns, adapters, ops = [], [], {}
    for kernel, exprs in outputs.items():
        desc = wgen.FunctionDescription(kernel)
        inputs = {a: desc.add_input_argument(a, type_info.MatrixType(lengths[a], 1)) for a in args}
        pairs = [(sym.symbols(str(ps)), inputs[a][k]) for a in args for k, ps in enumerate(plain[a])]
        if kernel == "mass_matrix":
            rows = [exprs[i * n_u:(i + 1) * n_u] for i in range(n_u)]
            value = sympy_conversion.from_sympy(__import__("sympy").Matrix(rows)).subs(pairs)
            n_out = (n_u, n_u)
        else:
            value = sympy_conversion.from_sympy(__import__("sympy").Matrix(exprs)).subs(pairs)
            n_out = (len(exprs), 1)
        desc.add_output_argument("out", False, value)
        code = wf.RustGenerator().generate(wgen.transpile(desc, wgen.OptimizationParams()))
        ops[kernel] = int(re.search(r"// total: (\d+)", code).group(1)) if "// total:" in code else 0
        fns.append(code)
        used_args = set(args)
        ret = adapter_return(kernel, lengths, n_u)
        if kernel == "mass_matrix":
            out_t, init = "Mat", f"[[0.0; {n_u}]; {n_u}]"
        else:
            out_t, init = "Vector", f"[0.0; {n_out[0]}]"
        call_args = ", ".join(
            f"&Col({a})" if a in used_args else f"&Col(_{a})" for a in args
        )
        adapters.append(
            f"#[inline(never)]\npub fn {kernel}({harness_params(lengths, used_args)}) -> {ret} {{\n"
            f"    let mut out = {out_t}({init});\n"
            f"    generated::{kernel}({call_args}, &mut out);\n"
            f"    out.0\n}}\n"
        )
    header = (
        f"// @generated by benches/peers/derive.py (wrenfold {wf.__version__}: from_sympy of\n"
        f"// SymPy's KanesMethod M, f, q̇, transpile with the default OptimizationParams,\n"
        f"// RustGenerator): the peer's `{name}`. Do not edit: run benches/peers/regenerate.sh.\n"
        f"use crate::wrenfold_support::{{Col, Mat, Vector}};\n\n"
        f"/// wrenfold's output, verbatim.\n"
        f"#[allow(clippy::all, clippy::pedantic, unused_parens, non_snake_case)]\n"
        f"pub mod generated {{\n"
    )
    body = "".join(textwrap_indent(fn) for fn in fns)
    text = header + body + "}\n\n// the harness layout\n" + "\n".join(adapters)
    os.makedirs(os.path.join(GEN, "wrenfold"), exist_ok=True)
    with open(os.path.join(GEN, "wrenfold", f"{name}.rs"), "w") as fh:
        fh.write(text)
    return ops


def textwrap_indent(code):
    return "".join(("    " + l if l.strip() else l) for l in code.rstrip("\n").splitlines(True)) + "\n\n"


def symforce_print_pow(self, expr, rational=None):
    """SymForce 0.12's `RustCodePrinter._print_Pow` with the base
    parenthesised (the one change): 0.12 prints `(a + u**2)**(-1/2)` as
    `a + u.powf(2).powf(-1/2)`, applying the power to the last term only."""
    base = self._print(expr.base)
    if not expr.base.is_Symbol:
        base = f"({base})"
    if expr.exp.is_rational:
        return f"{base}.powf({self._print_Rational(expr.exp)})"
    func = "powi" if expr.exp.is_integer else "powf"
    return f"{base}.{func}({self._print(expr.exp)})"


def symforce_print_mul(self, expr):
    """SymPy 1.14's `RustCodePrinter._print_Mul` casts every real,
    non-integer factor to float through a `TypeCast` that prints without
    brackets; SymForce's symbols are real, so `e*(a*b + c*d)` comes out as
    `e*a*b + c*d`. Patched: the generic `CodePrinter._print_Mul` (which
    brackets by precedence), skipping the cast."""
    from sympy.printing.codeprinter import CodePrinter

    return CodePrinter._print_Mul(self, expr)


def symforce_print_add(self, expr, order=None):
    """The same cast in `RustCodePrinter._print_Add`, skipped likewise."""
    from sympy.printing.codeprinter import CodePrinter

    return CodePrinter._print_Add(self, expr, order)


SYMFORCE_PATCHES = {
    "_print_Pow": symforce_print_pow,
    "_print_Mul": symforce_print_mul,
    "_print_Add": symforce_print_add,
}


def symforce_rust(name, outputs, plain, lengths, n_u, patched, subdir):
    """SymForce: `Codegen` with `RustConfig()` defaults (SymPy API, its
    `sf.cse` with the default optimisations, outputs as
    `Option<&mut nalgebra::SMatrix>` arguments; the arguments as column
    vectors), rendered by its own templates (and rustfmt). With `patched`,
    the printer's methods are those of `SYMFORCE_PATCHES` (brackets
    restored, nothing else changed); without, SymForce 0.12's printer as
    released on SymPy 1.14."""
    import re
    import tempfile

    import symforce

    symforce.set_symbolic_api("sympy")
    import symforce.symbolic as sf
    from symforce import codegen
    from symforce.codegen.backends.rust import rust_code_printer
    from symforce.codegen.backends.rust.rust_config import RustConfig
    from symforce.values import Values

    printer_cls = rust_code_printer.RustCodePrinter
    if not hasattr(printer_cls, "_kanegen_released"):
        # the methods as released (inherited ones looked up through the MRO)
        printer_cls._kanegen_released = {k: getattr(printer_cls, k) for k in SYMFORCE_PATCHES}
    for k, fn in SYMFORCE_PATCHES.items():
        setattr(printer_cls, k, fn if patched else printer_cls._kanegen_released[k])

    args = [a for a in ARGS if lengths[a] > 0]
    fns, adapters, ops = [], [], {}
    for kernel, exprs in outputs.items():
        inputs = Values()
        for a in args:
            inputs[a] = sf.Matrix(plain[a])
        if kernel == "mass_matrix":
            out = sf.Matrix([exprs[i * n_u:(i + 1) * n_u] for i in range(n_u)])
        else:
            out = sf.Matrix(exprs)
        outputs_v = Values()
        outputs_v[kernel] = out
        spec = codegen.Codegen(inputs=inputs, outputs=outputs_v, config=RustConfig(), name=kernel)
        with tempfile.TemporaryDirectory() as tmp:
            spec.generate_function(output_dir=tmp, skip_directory_nesting=True)
            path = [os.path.join(d, f) for d, _, fs in os.walk(tmp) for f in fs if f.endswith(".rs")][0]
            code = open(path).read()
        m = re.search(r"// Total ops: (\d+)", code)
        ops[kernel] = int(m.group(1)) if m else 0
        # the function alone (without the template's banner and `pub mod sym`)
        start = code.index("pub mod sym {") + len("pub mod sym {")
        end = code.rindex("} // mod sym")
        fns.append(code[start:end].strip("\n") + "\n")
        used_args = set(args)
        ret = adapter_return(kernel, lengths, n_u)
        call_args = ", ".join(
            f"&nalgebra::SVector::from(*{a if a in used_args else '_' + a})" for a in args
        )
        rows, cols = out.shape
        if kernel == "mass_matrix":
            conv = f"std::array::from_fn(|i| std::array::from_fn(|j| out[(i, j)]))"
        else:
            conv = "out.into()"
        adapters.append(
            f"#[inline(never)]\npub fn {kernel}({harness_params(lengths, used_args)}) -> {ret} {{\n"
            f"    let mut out = nalgebra::SMatrix::<f64, {rows}, {cols}>::zeros();\n"
            f"    generated::{kernel}({call_args}, Some(&mut out));\n"
            f"    {conv}\n}}\n"
        )
    which = ("`_print_Pow` patched to bracket a compound base, `_print_Mul`/`_print_Add` to skip SymPy's\n"
             "// bracket-dropping float cast (derive.py `SYMFORCE_PATCHES`)") if patched \
        else ("as released, unpatched: `_print_Pow` drops the brackets of a compound base, and SymPy's\n"
              "// `_print_Mul` those of a sum factor (real symbols)")
    header = (
        f"// @generated by benches/peers/derive.py (SymForce {symforce.__version__}: Codegen with\n"
        f"// RustConfig() defaults on SymPy's KanesMethod M, f, q̇; Rust printer:\n"
        f"// {which}): the peer's `{name}`.\n"
        f"// Do not edit: run benches/peers/regenerate.sh.\n\n"
        f"/// SymForce's output, verbatim (nalgebra types).\n"
        f"#[allow(clippy::all, clippy::pedantic, unused_parens, non_snake_case, unused_variables)]\n"
        f"pub mod generated {{\n"
    )
    text = header + "".join(textwrap_indent(fn) for fn in fns) + "}\n\n// the harness layout\n" + "\n".join(adapters)
    os.makedirs(os.path.join(GEN, subdir), exist_ok=True)
    with open(os.path.join(GEN, subdir, f"{name}.rs"), "w") as fh:
        fh.write(text)
    return ops


class Converter:
    """SymPy expression → CasADi SX, one SX node per distinct subexpression."""

    def __init__(self, symmap):
        self.memo = dict(symmap)

    def __call__(self, e):
        import casadi as ca
        import sympy as sm

        memo = self.memo
        if e in memo:
            return memo[e]
        if e.is_Number:
            r = ca.SX(float(e))
        elif e.is_Add:
            args = [self(a) for a in e.args]
            r = args[0]
            for a in args[1:]:
                r = r + a
        elif e.is_Mul:
            args = [self(a) for a in e.args]
            r = args[0]
            for a in args[1:]:
                r = r * a
        elif e.is_Pow:
            b, x = e.args
            cb = self(b)
            if x == -1:
                r = 1 / cb
            elif x == sm.Rational(1, 2):
                r = ca.sqrt(cb)
            elif x.is_Integer:
                r = cb ** int(x)
            else:
                r = cb ** float(x)
        elif isinstance(e, sm.atan2):
            r = ca.atan2(self(e.args[0]), self(e.args[1]))
        elif isinstance(e, sm.Function) and len(e.args) == 1:
            fn = {sm.sin: ca.sin, sm.cos: ca.cos, sm.tan: ca.tan, sm.atan: ca.atan,
                  sm.exp: ca.exp, sm.log: ca.log, sm.Abs: ca.fabs}[type(e)]
            r = fn(self(e.args[0]))
        else:
            raise TypeError(f"no CasADi form for {type(e)}: {e}")
        memo[e] = r
        return r


# --------------------------------------------------------------------------


def run_one(system, arg, python=sys.executable):
    out = subprocess.run(
        [python, os.path.abspath(__file__), "--one", system, str(arg)],
        check=True, capture_output=True, text=True,
    )
    return json.loads(out.stdout.strip().splitlines()[-1])


def derive_only(n):
    """Derivation time alone (KanesMethod, M, f), in a fresh process."""
    code = (
        "import sys, time; sys.path.insert(0, %r); import derive as d; "
        "import sympy, sympy.physics.mechanics; "
        "t0 = time.perf_counter(); d.nlink(%d); print(time.perf_counter() - t0)"
    ) % (HERE, n)
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True)
    return float(out.stdout.strip())


def main():
    if len(sys.argv) >= 4 and sys.argv[1] == "--one":
        one(sys.argv[2], sys.argv[3])
        return
    global GEN
    quick = "--quick" in sys.argv
    if "--out" in sys.argv:
        GEN = os.path.abspath(sys.argv[sys.argv.index("--out") + 1])
        os.environ["KANEGEN_PEERS_OUT"] = GEN
    custom_out = "--out" in sys.argv
    import casadi
    import sympy

    figures = {
        "machine": f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}",
        "sympy": sympy.__version__,
        "casadi": casadi.__version__,
        "date": time.strftime("%Y-%m-%d"),
        "nlink_derive_s": {},
        "models": {},
    }
    ns = [1, 2, 3, 4] if quick else ALL_NS
    for n in ns:
        # the best of two fresh-interpreter runs (the machine is shared)
        if n in KERNEL_NS or n == 3:
            r = run_one("nlink", n)
            figures["models"][r["model"]] = r
            d = min(r["derive_s"], derive_only(n))
        else:
            d = min(derive_only(n), derive_only(n))
        figures["nlink_derive_s"][str(n)] = d
        print(f"nlink n = {n:2}: KanesMethod {d:8.3f} s", flush=True)
    for variant in ["baked", "runtime"]:
        r = run_one("mga", variant)
        r["derive_s"] = min(r["derive_s"], run_one("mga", variant)["derive_s"])
        figures["models"][r["model"]] = r
        print(f"{r['model']}: KanesMethod {r['derive_s']:.3f} s", flush=True)
    if not quick or custom_out:
        os.makedirs(GEN, exist_ok=True)
        with open(os.path.join(GEN, "figures.json"), "w") as fh:
            json.dump(figures, fh, indent=1, sort_keys=True)
            fh.write("\n")


if __name__ == "__main__":
    main()
