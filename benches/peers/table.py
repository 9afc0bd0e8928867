#!/usr/bin/env python3
"""Markdown tables for BENCHMARKS.md from one run of the peers benchmark.

    cargo bench -p kanegen-peers --bench peers | tee /tmp/peers.txt
    python3 benches/peers/table.py /tmp/peers.txt [MORE_RUNS.txt ...]

Reads the divan tree (medians; with several runs, the least median of each
benchmark, as the machine is shared) and the `kanegen-ops` lines from that output,
and SymPy's, CasADi's, wrenfold's and SymForce's figures from
gen/figures.json (derive.py); the last tables (issue 17) put kanegen beside
the best of the four peers and Pinocchio's ABA. Plain
Python 3, no packages.
"""
import json
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
UNIT = {"ns": 1e-9, "µs": 1e-6, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def seconds(text):
    v, u = text.split()
    return float(v) * UNIT[u]


def parse(path):
    medians, ops, stack = {}, {}, []
    for line in open(path, encoding="utf-8"):
        if line.startswith("kanegen-ops "):
            _, model, rest = line.split(" ", 2)
            ops[model] = json.loads(rest)
            continue
        m = re.match(r"^((?:│  |   )*)[├╰]─ (\S+)", line)
        if not m:
            continue
        depth = len(m.group(1)) // 3
        name = m.group(2)
        stack = stack[:depth] + [name]
        # fastest │ slowest │ median │ mean │ samples │ iters
        cols = line[m.end():].rstrip("\n").split("│")
        if len(cols) < 3:
            continue
        med = cols[2].strip()
        if med:
            medians["/".join(stack)] = seconds(med)
    return medians, ops


def fmt_t(s):
    if s is None:
        return "—"
    for u, k in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6)):
        if s >= k:
            return f"{s / k:.3g} {u}"
    return f"{s / 1e-9:.3g} ns"


def ratio(a, b):
    return f"{a / b:.2f}×" if a and b else "—"


def main():
    medians, ops = parse(sys.argv[1])
    for more in sys.argv[2:]:
        m2, _ = parse(more)
        for k, v in m2.items():
            medians[k] = min(v, medians.get(k, v))
    fig = json.load(open(os.path.join(HERE, "gen", "figures.json")))
    models = [m for m in ops if m in fig["models"]]
    large = [m for m in ops if m not in fig["models"]]

    print("### Derivation\n")
    print("| model | SymPy `KanesMethod` (M, f) | kanegen derive | SymPy / kanegen | target ≥ 50× |")
    print("|---|---|---|---|---|")
    for m in models:
        if m.startswith("nlink_cart_"):
            n = m.rsplit("_", 1)[1]
            sym = fig["nlink_derive_s"][n]
            kg = medians.get(f"derive/nlink/{n}")
        else:
            sym = fig["models"][m]["derive_s"]
            kg = medians.get(f"derive/{m}")
        r = sym / kg if kg else None
        ok = "met" if r and r >= 50 else "**missed**"
        rs = f"{r:.0f}×" if r else "—"
        print(f"| {m} | {fmt_t(sym)} | {fmt_t(kg)} | {rs} | {ok} |")

    print("\n### Operations after CSE (M + f)\n")
    print("| model | kanegen M | kanegen f | SymPy cse M | SymPy cse f | CasADi M | CasADi f | kanegen / SymPy | target ≤ 0.7× |")
    print("|---|---|---|---|---|---|---|---|---|")
    for m in models:
        k = ops[m]
        s = fig["models"][m]["sympy"]
        c = fig["models"][m]["casadi"]
        km, kf = k["mass_matrix"], k["forcing"]
        sm_, sf = s["mass_matrix"]["ops_after_cse"], s["forcing"]["ops_after_cse"]
        cm = f'{c["mass_matrix"]["n_instructions"]} ({c["mass_matrix"]["arithmetic"]})'
        cf = f'{c["forcing"]["n_instructions"]} ({c["forcing"]["arithmetic"]})'
        r = (km + kf) / (sm_ + sf)
        ok = "met" if r <= 0.7 else "**missed**"
        print(f"| {m} | {km} | {kf} | {sm_} | {sf} | {cm} | {cf} | {r:.2f}× | {ok} |")

    print("\n### Kernel time per call (divan medians)\n")
    print("| model | kernel | kanegen | SymPy Rust | CasADi C -O3 | kanegen / best peer | target |")
    print("|---|---|---|---|---|---|---|")
    for m in models:
        for kern, sym, cas, target in [
            ("mass_matrix", "sympy", "casadi", 0.5),
            ("forcing", "sympy", "casadi", 0.5),
            ("udot", "sympy_lu", "casadi_lu", 1.0),
            ("rhs", "sympy_lu", "casadi_lu", 1.0),
        ]:
            k = medians.get(f"{m}/{kern}/kanegen")
            s = medians.get(f"{m}/{kern}/{sym}")
            c = medians.get(f"{m}/{kern}/{cas}")
            best = min(x for x in (s, c) if x)
            r = k / best
            ok = "met" if r <= target else "**missed**"
            tgt = "≤ 0.5×" if target < 1 else "< 1× (faster)"
            extra = ""
            if kern == "udot":
                extra = f" (kanegen M, f + LU: {fmt_t(medians.get(f'{m}/udot/kanegen_mf_lu'))})"
            print(f"| {m} | `{kern}`{extra} | {fmt_t(k)} | {fmt_t(s)} | {fmt_t(c)} | {r:.2f}× | {tgt}: {ok} |")

    print("\n### MGA: hand-written Newton–Euler (runtime geometry) vs kanegen\n")
    hw = "mga_hand_written"
    print("| kernel | hand-written | kanegen baked | kanegen runtime geometry | kanegen baked / hand-written |")
    print("|---|---|---|---|---|")
    rows = [
        ("M and f", f"{hw}/mass_matrix_and_forcing", None),
        ("u̇ (hand-written: Gauss with pivoting)", f"{hw}/udot", "udot"),
        ("u̇ (hand-written M, f + nalgebra LU)", f"{hw}/udot_lu", "udot"),
        ("rhs", f"{hw}/rhs", "rhs"),
    ]
    for label, key, kern in rows:
        h = medians.get(key)
        if kern is None:
            kb = (medians.get("mga/mass_matrix/kanegen") or 0) + (medians.get("mga/forcing/kanegen") or 0)
            kr = (medians.get("mga_runtime/mass_matrix/kanegen") or 0) + (medians.get("mga_runtime/forcing/kanegen") or 0)
        else:
            kb = medians.get(f"mga/{kern}/kanegen")
            kr = medians.get(f"mga_runtime/{kern}/kanegen")
        print(f"| {label} | {fmt_t(h)} | {fmt_t(kb)} | {fmt_t(kr)} | {ratio(kb, h)} |")

    strongest(medians, ops, fig, models)

    print("\n### Large n-link carts: kanegen's derivation + emission, operations; `udot` (the recursion, and the looped solve) against Pinocchio's ABA\n")
    print("| n | kanegen derive + lower + emit | target < 2 s | kanegen `udot` operations | kanegen `udot` (recursion) | looped `udot` | Pinocchio `aba` | kanegen / Pinocchio | ahead |")
    print("|---|---|---|---|---|---|---|---|---|")
    for m in large:
        n = m.rsplit("_", 1)[1]
        d = medians.get(f"derive/nlink_large_and_emit/{n}")
        ok = "met" if d is not None and d < 2.0 else "**missed**"
        k = medians.get(f"nlink_large/kanegen_udot_{n}")
        lo = medians.get(f"nlink_large/udot_looped_{n}")
        p = medians.get(f"nlink_large/pinocchio_aba_{n}")
        r = ratio(k, p)
        ahead = "—" if k is None or p is None else ("yes" if k < p else "**no**")
        print(f"| {n} | {fmt_t(d)} | {ok} | {ops[m].get('udot', '—')} | {fmt_t(k)} | {fmt_t(lo)} | {fmt_t(p)} | {r} | {ahead} |")

    print("\n### `udot` unrolled against looped at one size (the threshold `LOOPED_FROM`)\n")
    print("| n | unrolled | looped | looped / unrolled | Pinocchio `aba` | looped / Pinocchio |")
    print("|---|---|---|---|---|---|")
    for n in (8, 12, 16, 24):
        un = medians.get(f"nlink_large/udot_unrolled_{n}")
        lo = medians.get(f"nlink_large/udot_looped_{n}")
        p = medians.get(f"nlink_cart_{n}/udot/pinocchio_aba")
        print(f"| {n} | {fmt_t(un)} | {fmt_t(lo)} | {ratio(lo, un)} | {fmt_t(p)} | {ratio(lo, p)} |")

    print("\n### SymPy derivation, n = 1…24 (fresh interpreter each)\n")
    ns = sorted(fig["nlink_derive_s"], key=int)
    print("| n | " + " | ".join(ns) + " |")
    print("|---" * (len(ns) + 1) + "|")
    print("| SymPy (s) | " + " | ".join(f"{fig['nlink_derive_s'][n]:.3g}" for n in ns) + " |")


def verdict(r, target):
    return "met" if r is not None and r <= target else "**missed**"


def strongest(medians, ops, fig, models):
    """The tables of issue 17: kanegen against the best of SymPy, CasADi,
    wrenfold and SymForce (kernel time and operation counts), and u̇ against
    Pinocchio's ABA."""
    peers = [("SymPy", "sympy"), ("CasADi", "casadi"), ("wrenfold", "wrenfold"), ("SymForce", "symforce")]

    print("\n### Against the strongest peers: M and f (target ≤ 0.8× the best peer)\n")
    print("| model | kernel | kanegen | SymPy | CasADi | wrenfold | SymForce | kanegen / best peer | target ≤ 0.8× |")
    print("|---|---|---|---|---|---|---|---|---|")
    for m in models:
        for kern in ("mass_matrix", "forcing"):
            k = medians.get(f"{m}/{kern}/kanegen")
            got = {label: medians.get(f"{m}/{kern}/{key}") for label, key in peers}
            avail = {l: v for l, v in got.items() if v}
            if not avail or not k:
                continue
            best = min(avail, key=avail.get)
            r = k / avail[best]
            cells = " | ".join(fmt_t(got[l]) for l, _ in peers)
            print(f"| {m} | `{kern}` | {fmt_t(k)} | {cells} | {r:.2f}× ({best}) | {verdict(r, 0.8)} |")

    print("\n### Against the strongest peers: operations (target ≤ the best peer's)\n")
    print("Each tool's own count: kanegen `Program::op_count`; SymPy `count_ops` after `cse`;"
          " CasADi's arithmetic instructions; wrenfold's `// total:`; SymForce's `Total ops`.\n")
    print("| model | kernel | kanegen | SymPy | CasADi | wrenfold | SymForce | kanegen / best | target ≤ 1× |")
    print("|---|---|---|---|---|---|---|---|---|")
    for m in models:
        fm = fig["models"].get(m, {})
        for kern in ("mass_matrix", "forcing"):
            k = ops[m][kern]
            got = {
                "SymPy": fm.get("sympy", {}).get(kern, {}).get("ops_after_cse"),
                "CasADi": fm.get("casadi", {}).get(kern, {}).get("arithmetic"),
                "wrenfold": fm.get("wrenfold", {}).get("ops", {}).get(kern),
                "SymForce": fm.get("symforce", {}).get("ops", {}).get(kern),
            }
            avail = {l: v for l, v in got.items() if v}
            if not avail:
                continue
            best = min(avail, key=avail.get)
            r = k / avail[best]
            cells = " | ".join(str(got[l]) if got[l] is not None else "—" for l, _ in peers)
            print(f"| {m} | `{kern}` | {k} | {cells} | {r:.2f}× ({best}) | {verdict(r, 1.0)} |")

    print("\n### Against the strongest peers: u̇ (targets ≤ 0.4× the best peer's M, f + LU; ≤ 0.25× Pinocchio's ABA)\n")
    print("| model | kanegen `udot` | SymPy + LU | CasADi + LU | wrenfold + LU | SymForce + LU | Pinocchio `aba` | kanegen / best M, f + LU | ≤ 0.4× | kanegen / Pinocchio | ≤ 0.25× |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for m in models + ["rigid_body"]:
        k = medians.get(f"{m}/udot/kanegen")
        if not k:
            continue
        got = {label: medians.get(f"{m}/udot/{key}_lu") for label, key in peers}
        avail = {l: v for l, v in got.items() if v}
        pin = medians.get(f"{m}/udot/pinocchio_aba") or medians.get(f"{m}/udot/pinocchio_aba_locked")
        cells = " | ".join(fmt_t(got[l]) for l, _ in peers)
        if avail:
            best = min(avail, key=avail.get)
            r = k / avail[best]
            lu = f"{r:.2f}× ({best}) | {verdict(r, 0.4)}"
        else:
            lu = "— | —"
        if pin:
            rp = k / pin
            # the 0.25× target is set for the n-link family, n ≤ 24
            pv = verdict(rp, 0.25) if m.startswith("nlink_cart_") else ("ahead" if rp < 1 else "behind")
            pr = f"{rp:.2f}× | {pv}"
        else:
            pr = "— | —"
        print(f"| {m} | {fmt_t(k)} | {cells} | {fmt_t(pin)} | {lu} | {pr} |")


if __name__ == "__main__":
    main()
