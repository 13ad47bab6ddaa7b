#!/usr/bin/python3
"""RAE-Plan against RAE, seed by seed: the paired comparison of a sweep's runs (shared by
scripts/evaluate's README and scripts/report_sweep's HTML page).

    python3 scripts/sweep_stats.py paired-md DIR/runs.jsonl     the Markdown table
    python3 scripts/sweep_stats.py paired-md DIR/runs.jsonl BASE OTHER   another pair of
                                       engines (e.g. rae-plan upom); default rae rae-plan

Both engines run the same worlds (a seed fixes the parts, the faulty ones and the sensor noise),
so the comparison is paired. Success: two-sided Fisher exact test on the success counts. Cost:
seeds where both succeeded, mean of (rae-plan - rae) with a two-sided sign-flip permutation test
(20,000 draws, fixed seed); delta score: mean of (rae-plan - rae) over all seeds, same test.
Significant: p < 0.05.
"""
import json
import math
import random
import sys
from collections import defaultdict

def paired_header(base="rae", other="rae-plan"):
    return ["order", f"success {base} → {other}", "p", "Δ score", "p", "paired seeds",
            f"cost {base}", f"cost {other}", "Δ cost", "p", "verdict"]


PAIRED_HEADER = paired_header()


def fisher(a, n1, b, n2):
    """Two-sided Fisher exact p for a/n1 vs b/n2 successes."""
    k, n = a + b, n1 + n2

    def p(x):
        return math.comb(k, x) * math.comb(n - k, n1 - x) / math.comb(n, n1)
    p0 = p(a)
    return min(1.0, sum(p(x) for x in range(max(0, k - n2), min(k, n1) + 1)
                        if p(x) <= p0 * (1 + 1e-9)))


def sign_flip(d, draws=20000):
    if not d:
        return float("nan")
    rng = random.Random(12345)
    obs = abs(sum(d))
    hits = sum(1 for _ in range(draws)
               if abs(sum(x if rng.random() < 0.5 else -x for x in d)) >= obs - 1e-12)
    return (hits + 1) / (draws + 1)


def fmt_p(p):
    return "-" if math.isnan(p) else "< 0.001" if p < 0.001 else f"{p:.3f}"


def paired_rows(runs, base="rae", other="rae-plan"):
    """One row (list of cells, as paired_header(base, other)) per order that both engines ran on
    some seed. `runs`: result dicts (runs.jsonl lines)."""
    by_order = defaultdict(dict)
    for r in runs:
        by_order[r["order"]][(r["engine"], r["seed"])] = r
    rows = []
    for order in sorted(by_order):
        R = by_order[order]
        seeds = sorted({s for (e, s) in R if e == base} & {s for (e, s) in R if e == other})
        if not seeds:
            continue
        a = sum(R[(base, s)]["success"] for s in seeds)
        b = sum(R[(other, s)]["success"] for s in seeds)
        ps = fisher(b, len(seeds), a, len(seeds))
        both = [s for s in seeds if R[(base, s)]["success"] and R[(other, s)]["success"]]
        d = [R[(other, s)]["cost"] - R[(base, s)]["cost"] for s in both]
        c0 = sum(R[(base, s)]["cost"] for s in both) / len(both) if both else float("nan")
        c1 = sum(R[(other, s)]["cost"] for s in both) / len(both) if both else float("nan")
        pc = sign_flip(d)
        dm = sum(d) / len(d) if d else float("nan")
        ds = [R[(other, s)]["score"] - R[(base, s)]["score"] for s in seeds]
        dsm = sum(ds) / len(ds)
        pds = sign_flip(ds) if any(ds) else 1.0
        better = (b > a and ps < 0.05) or (dm < 0 and pc < 0.05) or (dsm > 0 and pds < 0.05)
        worse = (b < a and ps < 0.05) or (dm > 0 and pc < 0.05) or (dsm < 0 and pds < 0.05)
        verdict = (f"{other} better" if better and not worse else
                   f"{other} worse" if worse and not better else
                   "mixed" if worse and better else "no significant difference")
        fc = lambda c, f: "-" if math.isnan(c) else format(c, f)  # noqa: E731 (no seed where both succeeded)
        rows.append([order, f"{a}/{len(seeds)} → {b}/{len(seeds)}", fmt_p(ps), f"{dsm:+.2f}",
                     fmt_p(pds), str(len(both)), fc(c0, ".1f"), fc(c1, ".1f"), fc(dm, "+.1f"),
                     fmt_p(pc), verdict])
    return rows


def load_runs(path):
    runs = []
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.strip():
                runs.append(json.loads(line))
    return runs


def main(argv):
    if len(argv) not in (3, 5) or argv[1] != "paired-md":
        print(__doc__, file=sys.stderr)
        return 2
    base, other = argv[3:5] if len(argv) == 5 else ("rae", "rae-plan")
    header = paired_header(base, other)
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for row in paired_rows(load_runs(argv[2]), base, other):
        print("| " + " | ".join(row) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
