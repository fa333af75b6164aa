#!/usr/bin/env python3
"""Summarise a Google Benchmark JSON file of ntrailer_bench (docs/performance.md).

    build/bin/ntrailer_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
        --benchmark_out=bench.json --benchmark_out_format=json
    python3 tests/bench/analyse.py bench.json [more.json ...]

Prints the median of every benchmark (with several files: the row of the file whose median is the
median over the files, and the range over the files — the load of a shared machine changes between
whole runs), the framework/plain ratios of the
Sim1 runs, and the fit t(N) = a + b·N of the controller step and plant derivative medians. The fit
minimises the relative residuals (weights 1/t²), so N = 1 counts as much as N = 30; it prints R²
and the largest relative residual (linear in N if both are small).
"""
import json
import re
import sys


def medians(doc):
    out = {}
    for b in doc["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        name = b.get("run_name", b["name"])
        # Without repetitions there are only iteration rows: take them as they are.
        if b.get("run_type") == "aggregate" or name not in out:
            out[name] = b
    return out


def to_ns(b, key):
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b.get("time_unit", "ns")]
    return b[key] * scale


def fit(points):
    """Weighted least squares y ≈ a + b x with weights 1/y² (relative residuals)."""
    w = [1.0 / (y * y) for _, y in points]
    sw = sum(w)
    sx = sum(wi * x for wi, (x, _) in zip(w, points))
    sy = sum(wi * y for wi, (_, y) in zip(w, points))
    sxx = sum(wi * x * x for wi, (x, _) in zip(w, points))
    sxy = sum(wi * x * y for wi, (x, y) in zip(w, points))
    b = (sw * sxy - sx * sy) / (sw * sxx - sx * sx)
    a = (sy - b * sx) / sw
    mean = sum(y for _, y in points) / len(points)
    ss_tot = sum((y - mean) ** 2 for _, y in points)
    ss_res = sum((y - (a + b * x)) ** 2 for x, y in points)
    r2 = 1.0 - ss_res / ss_tot if ss_tot > 0 else 1.0
    worst = max(abs(y - (a + b * x)) / y for x, y in points)
    return a, b, r2, worst


def combine(per_file):
    """Per benchmark, the row of the file whose cpu_time is the median (the lower one for an even
    number of files), so time and items/s stay consistent; plus the cpu_time range over the files."""
    out, spread = {}, {}
    for name in per_file[0]:
        rows = sorted((m[name] for m in per_file if name in m), key=lambda r: r["cpu_time"])
        out[name] = rows[(len(rows) - 1) // 2]
        spread[name] = (rows[0], rows[-1])
    return out, spread


def fmt_time(ns):
    if ns >= 1e6:
        return f"{ns / 1e6:.2f} ms"
    if ns >= 1e3:
        return f"{ns / 1e3:.2f} us"
    return f"{ns:.1f} ns"


def main(paths):
    per_file = []
    for path in paths:
        with open(path) as f:
            doc = json.load(f)
        ctx = doc.get("context", {})
        print(f"{path}: host {ctx.get('host_name', '?')}, {ctx.get('num_cpus', '?')} CPUs at "
              f"{ctx.get('mhz_per_cpu', '?')} MHz, load {ctx.get('load_avg', '?')}")
        per_file.append(medians(doc))
    med, spread = combine(per_file)
    many = len(per_file) > 1
    print(f"\n{'benchmark (median)':42s} {'real':>12s} {'cpu':>12s} {'items/s':>12s}" +
          (f"   {'cpu range over files':>24s}" if many else ""))
    for name, b in med.items():
        ips = b.get("items_per_second")
        ips_s = f"{ips:.4g}" if ips else ""
        lo, hi = spread[name]
        rng = f"   {fmt_time(to_ns(lo, 'cpu_time')):>11s} – {fmt_time(to_ns(hi, 'cpu_time')):<10s}" if many else ""
        print(f"{name:42s} {fmt_time(to_ns(b, 'real_time')):>12s} {fmt_time(to_ns(b, 'cpu_time')):>12s} {ips_s:>12s}{rng}")

    for kind in ("CsvLog", "NoLog"):
        fw, pl = med.get(f"Sim1/Framework/{kind}"), med.get(f"Sim1/Plain/{kind}")
        if fw and pl:
            print(f"\nSim1 {kind}: framework/plain = {to_ns(fw, 'cpu_time') / to_ns(pl, 'cpu_time'):.3f} (cpu), "
                  f"{to_ns(fw, 'real_time') / to_ns(pl, 'real_time'):.3f} (real)")

    for kind in ("CsvLog", "NoLog"):
        r = next((b for n, b in med.items() if n.startswith(f"Sim1/Ratio/{kind}")), None)
        if r and "framework_over_plain" in r:
            print(f"Sim1/Ratio/{kind} (alternating runs): framework {r['framework_ms']:.1f} ms, plain {r['plain_ms']:.1f} ms, "
                  f"framework/plain = {r['framework_over_plain']:.3f}")

    for family, suffix in (("BM_ControllerStep", ""), ("BM_PlantDerivative", ""), ("BM_PlantRk4", "/generic:0"),
                           ("BM_PlantRk4", "/generic:1")):
        pts = []
        for name, b in med.items():
            m = re.fullmatch(family + r"/N:(\d+)" + suffix, name)
            if m:
                pts.append((int(m.group(1)), to_ns(b, "cpu_time")))
        if len(pts) >= 3:
            pts.sort()
            a, b, r2, worst = fit(pts)
            print(f"\n{family}{suffix}: t(N) = {a:.1f} ns + {b:.2f} ns * N   (R^2 = {r2:.5f}, largest residual {100 * worst:.1f} %)")
            for x, y in pts:
                print(f"  N = {x:3d}: {y:8.1f} ns  (fit {a + b * x:8.1f} ns, {y / x:6.1f} ns per trailer)")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
