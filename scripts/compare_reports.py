#!/usr/bin/env python3
"""Compares two verify report.json files, less their wall times: every result by (scenario, check, item),
every figure series by (figure, series). Prints what differs beyond a relative 1e-12 and exits 1 if any.
Usage: compare_reports.py OLD/report.json NEW/report.json [--tolerance 1e-12]"""
import json, math, sys

def close(a, b, tol):
    if a is None or b is None:
        return a is None and b is None
    if isinstance(a, str) or isinstance(b, str):
        return a == b
    if math.isinf(a) or math.isinf(b):
        return a == b
    return abs(a - b) <= tol * max(abs(a), abs(b), 1e-300) or abs(a - b) <= 1e-300

def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    tol = float(sys.argv[sys.argv.index("--tolerance") + 1]) if "--tolerance" in sys.argv else 1e-12
    old, new = (json.load(open(p)) for p in args[:2])
    timing = ("wall time", "cheapest setting")
    key = lambda r: (r["scenario"], r["item"])
    o = {key(r): r for r in old["results"]}
    n = {key(r): r for r in new["results"]}
    diffs = 0
    for k in sorted(set(o) | set(n)):
        if k not in o or k not in n:
            print("only in", "old" if k in o else "new", k); diffs += 1; continue
        for f in ("outcome", "computed", "reference", "tolerance"):
            if any(t in k[1] for t in timing) and f == "computed":
                continue
            if not close(o[k][f], n[k][f], tol):
                print(k, f, o[k][f], "->", n[k][f]); diffs += 1
        if o[k]["check"] != n[k]["check"]:
            print(k, "check renamed", o[k]["check"], "->", n[k]["check"])
    of = {f["name"]: f for f in old["figures"]}
    nf = {f["name"]: f for f in new["figures"]}
    for name in sorted(set(of) | set(nf)):
        if name not in of or name not in nf:
            print("figure only in", "old" if name in of else "new", name); diffs += 1; continue
        if "trade_off" in name:  # x is the wall time
            continue
        os = {s["label"]: s for s in of[name]["series"]}
        ns = {s["label"]: s for s in nf[name]["series"]}
        for label in sorted(set(os) | set(ns)):
            if label not in os or label not in ns:
                print("series only in", "old" if label in os else "new", name, label); diffs += 1; continue
            for axis in ("x", "y"):
                a, b = os[label][axis], ns[label][axis]
                if len(a) != len(b) or not all(close(p, q, tol) for p, q in zip(a, b)):
                    print("figure", name, label, axis, "differs"); diffs += 1
    print(f"{len(n)} results and {len(nf)} figures compared to {tol:g}: {diffs} differences")
    return 1 if diffs else 0

sys.exit(main())
