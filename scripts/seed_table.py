#!/usr/bin/env python3
"""Per-seed and mean +- std tables of `tandem report` JSON files (docs/results.md's seed tables).

Usage: scripts/seed_table.py LABEL=DIR/report.json [LABEL=DIR/report.json ...]
Prints one Markdown table per section (main, generalization): a row per scenario, a column per seed with
SR / collision-free SR in percent, then the mean +- std over the seeds (population std), then the object path
length, the command smoothness and the equivariance error averaged over seeds.
"""
import json
import statistics
import sys


def row_key(r):
    return r["scenario"] + (f" (L {r['bar_length']:.1f} m)" if abs(r["bar_length"] - 2.0) > 1e-9 else "")


def fmt_ms(values, scale=100.0, digits=1):
    v = [x * scale for x in values]
    sd = statistics.pstdev(v) if len(v) > 1 else 0.0
    return f"{statistics.mean(v):.{digits}f} ± {sd:.{digits}f}"


def main():
    runs = []
    for arg in sys.argv[1:]:
        label, path = arg.split("=", 1)
        with open(path) as f:
            runs.append((label, json.load(f)))
    for section in ("main", "generalization"):
        rows = {}
        for label, rep in runs:
            for r in rep.get(section, []):
                rows.setdefault(row_key(r), {})[label] = r
        if not rows:
            continue
        labels = [l for l, _ in runs]
        print(f"\n**{section}** (SR / collision-free SR, %; 100 trials of 70 s per seed)\n")
        print("| scenario | " + " | ".join(labels) + " | SR mean ± std | CF-SR mean ± std | L_obj [m] | Δa | at bounds | equivariance |")
        print("|---" * (len(labels) + 7) + "|")
        for name, per in rows.items():
            cells = []
            for l in labels:
                r = per.get(l)
                cells.append("--" if r is None else f"{100 * r['success_rate']:.0f} / {100 * r['collision_free_success_rate']:.0f}")
            rs = [per[l] for l in labels if l in per]
            lengths = [r["path_length"]["object"]["mean"] for r in rs if r["path_length"]["object"]["n"] > 0]
            da = [r["mean_action_rate"] for r in rs if r.get("mean_action_rate") is not None]
            ab = [r["fraction_at_bounds"] for r in rs if r.get("fraction_at_bounds") is not None]
            eq = [r["equivariance_error"] for r in rs if r.get("equivariance_error") is not None]
            print(f"| {name} | " + " | ".join(cells) +
                  f" | {fmt_ms([r['success_rate'] for r in rs])} | {fmt_ms([r['collision_free_success_rate'] for r in rs])}"
                  f" | {fmt_ms(lengths, 1.0, 2) if lengths else '--'} | {fmt_ms(da, 1.0, 3) if da else '--'}"
                  f" | {fmt_ms(ab) + ' %' if ab else '--'} | {fmt_ms(eq, 1.0, 3) if eq else '--'} |")


if __name__ == "__main__":
    main()
