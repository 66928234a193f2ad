#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Tables of the SDAU noise benchmark (Markdown), from the rows bench_sdau_noise_set wrote.

Usage: sdau_noise_tables.py DATA_DIR RESULTS_DIR [options]
  --methods A,B,...     methods to tabulate (default: sdau,cpc; the first is the subject)
  --subset all|dev|mini dev: PSB positions 1-2 per category and seeds 1-2; mini: position 1
                        and seed 1 (default all)
  --ablation BASE:X,Y   rows of X, Y, ... against BASE (methods named in RESULTS_DIR)
  --cv A,B,...          out-of-fold choice among these methods (cross-validation by category,
                        fold f = PSB positions f and f + 4), on the mean 1-RI over the uniform
                        levels 0 to 1 %
  --source psb|shape    the clouds of the ablation table (default psb)
  --levels LIST         the ablation table's noise levels, e.g. 0.005,0.01 (default all)
  --max-seed N          only seeds 1..N (with any subset)
  --max-position N      only PSB models at positions 1..N of their category
  --sections LIST       which tables (default all): uniform,shapes,scans,estimate,skeleton,
                        category,clean,ablation,cv

Noise level: sigma of Gaussian noise as a fraction of the bounding-box diagonal (for scans,
at the object's centre, growing with the square of the depth). Every figure is a mean over
the clouds of a row; 'spread' is the standard deviation over the seeds of the per-seed
means, the yardstick of the monotonicity check.
"""
import csv
import math
import os
import sys
from collections import defaultdict

UNIFORM_LEVELS = [0.0, 0.001, 0.0025, 0.005, 0.01, 0.015]


def pct(level):
    return "none" if level == 0 else "%g %%" % (100 * level)


def read_manifest(data):
    rows = {}
    with open(os.path.join(data, "manifest.tsv")) as f:
        for r in csv.DictReader(f, delimiter="\t"):
            r["level"] = float(r["level"])
            r["seed"] = int(r["seed"])
            r["fold"] = int(r["fold"])
            r["position"] = int(r["position"])
            r["sigma"] = float(r["sigma"])
            r["diagonal"] = float(r["diagonal"])
            rows[r["name"]] = r
    return rows


def read_results(results, method):
    path = os.path.join(results, method + ".tsv")
    out = {}
    if not os.path.exists(path):
        return out
    with open(path) as f:
        lines = [l for l in f if not l.startswith("#")]
    for r in csv.DictReader(lines, delimiter="\t"):
        for k in r:
            if k != "cloud":
                r[k] = float(r[k])
        out[r["cloud"]] = r
    return out


LIMITS = {"seed": 1 << 30, "position": 1 << 30}


def in_subset(m, subset):
    if m["seed"] > LIMITS["seed"] or (m["source"] == "psb" and m["position"] > LIMITS["position"]):
        return False
    if subset == "dev":
        return m["seed"] <= 2 and (m["source"] != "psb" or m["position"] <= 2)
    if subset == "mini":
        return m["seed"] <= 1 and (m["source"] != "psb" or m["position"] <= 1)
    return True


def selection(subset):
    text = {"dev": "dev subset: positions 1-2, seeds 1-2", "mini": "mini subset: position 1, seed 1",
            "all": "152 models, 8 seeds"}[subset]
    limits = ["seeds <= %d" % LIMITS["seed"]] if LIMITS["seed"] < 1 << 30 else []
    limits += ["positions <= %d" % LIMITS["position"]] if LIMITS["position"] < 1 << 30 else []
    return text + ("; " + ", ".join(limits) if limits else "")


def mean(xs):
    xs = list(xs)
    return sum(xs) / len(xs) if xs else float("nan")


def std(xs):
    xs = list(xs)
    if len(xs) < 2:
        return float("nan")
    m = mean(xs)
    return math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1))


def fmt(x, digits=3):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else "%.*f" % (digits, x)


class Cell:
    """Clouds of one row for one method: means and the seed spread."""

    def __init__(self, clouds, res, field="rand_error"):
        self.rows = [(c, res[c["name"]]) for c in clouds if c["name"] in res]
        self.complete = len(self.rows) == len(clouds) and clouds
        self.n = len(self.rows)
        self.field = field

    def value(self, field=None):
        return mean(r[field or self.field] for _, r in self.rows)

    def spread(self, field=None):
        per_seed = defaultdict(list)
        for c, r in self.rows:
            per_seed[c["seed"]].append(r[field or self.field])
        return std(mean(v) for v in per_seed.values()) if len(per_seed) > 1 else float("nan")


def select(manifest, subset, **want):
    out = []
    for m in manifest.values():
        if not in_subset(m, subset):
            continue
        if all(abs(m[k] - v) < 1e-12 if isinstance(v, float) else m[k] == v for k, v in want.items()):
            out.append(m)
    return sorted(out, key=lambda m: m["name"])


def uniform_table(manifest, res, methods, subset, source, title):
    print("\n%s\n" % title)
    head = "| noise | clouds |"
    sep = "| --- | --- |"
    for m in methods:
        head += " %s 1-RI (spread) | %s parts |" % (m, m)
        sep += " --- | --- |"
    if source == "shape":
        head += " %s all parts IoU >= 0.8 |" % methods[0]
        sep += " --- |"
    head += " reference parts |"
    sep += " --- |"
    print(head)
    print(sep)
    monotone = {m: [] for m in methods}
    for level in UNIFORM_LEVELS:
        clouds = select(manifest, subset, kind="uniform", source=source, level=level)
        if not clouds:
            continue
        line = "| %s | %d |" % (pct(level), len(clouds))
        human = None
        for i, m in enumerate(methods):
            cell = Cell(clouds, res[m])
            if cell.n == 0:
                line += " - | - |"
                continue
            mark = "" if cell.complete else " (%d)" % cell.n
            line += " %s (%s)%s | %s |" % (fmt(cell.value()), fmt(cell.spread()), mark,
                                            fmt(cell.value("parts"), 2))
            monotone[m].append((level, cell.value(), cell.spread()))
            if human is None:
                human = cell.value("human_parts")
        if source == "shape":
            cell = Cell(clouds, res[methods[0]])
            line += " %s |" % (fmt(mean(1.0 if r["worst_iou"] >= 0.8 else 0.0 for _, r in cell.rows), 2)
                               if cell.n else "-")
        line += " %s |" % fmt(human, 2)
        print(line)
    notes = []
    for m, seq in monotone.items():
        bad = []
        for (l0, v0, s0), (l1, v1, s1) in zip(seq, seq[1:]):
            tol = max(x for x in (s0, s1, 0.0) if not math.isnan(x))
            if v1 < v0 - tol:
                bad.append("%s -> %s" % (pct(l0), pct(l1)))
        notes.append("%s %s" % (m, "monotone within the seed spread" if not bad else
                                "not monotone: " + ", ".join(bad)))
    print("\n" + "; ".join(notes) + ".")


def scans_table(manifest, res, methods, subset):
    print("\nDepth scans (one and three viewpoints, noise along the rays growing with the "
          "square of the depth; level = sigma at the object's centre)\n")
    head = "| source | views | noise | clouds |" + "".join(" %s 1-RI | %s parts |" % (m, m) for m in methods) + " reference parts |"
    print(head)
    print("| --- " * (head.count("|") - 1) + "|")
    for source in ("psb", "shape"):
        for kind in ("scan1", "scan3"):
            levels = sorted({m["level"] for m in manifest.values() if m["kind"] == kind})
            for level in levels:
                clouds = select(manifest, subset, kind=kind, source=source, level=level)
                if not clouds:
                    continue
                line = "| %s | %s | %s | %d |" % (source, kind[-1], pct(level), len(clouds))
                human = None
                for m in methods:
                    cell = Cell(clouds, res[m])
                    if cell.n == 0:
                        line += " - | - |"
                        continue
                    line += " %s%s | %s |" % (fmt(cell.value()), "" if cell.complete else " (%d)" % cell.n,
                                              fmt(cell.value("parts"), 2))
                    human = human if human is not None else cell.value("human_parts")
                print(line + " %s |" % fmt(human, 2))


def estimate_table(manifest, res, method, subset):
    print("\nNoise estimate of %s on the uniform clouds (ratio of the estimated to the true "
          "sigma; spacing: the estimate relative to the clean cloud's)\n" % method)
    print("| source | noise | clouds | median ratio | 5 % - 95 % | within 30 % | spacing ratio, median |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    r = res[method]
    for source in ("psb", "shape"):
        clean = {}
        for c in select(manifest, subset, kind="uniform", source=source, level=0.0):
            if c["name"] in r:
                clean[c["model"]] = r[c["name"]]["spacing"]
        for level in UNIFORM_LEVELS:
            clouds = select(manifest, subset, kind="uniform", source=source, level=level)
            rows = [(c, r[c["name"]]) for c in clouds if c["name"] in r]
            if not rows or rows[0][1]["noise"] < 0:
                continue
            if level == 0:
                est = sorted(x["noise"] for _, x in rows)
                print("| %s | none | %d | estimate %s %% of the diagonal (median) | %s - %s %% | - | 1 |" % (
                    source, len(rows), fmt(100 * est[len(est) // 2], 3), fmt(100 * est[int(0.05 * (len(est) - 1))], 3),
                    fmt(100 * est[int(0.95 * (len(est) - 1))], 3)))
                continue
            ratios = sorted(x["noise"] / level for _, x in rows)
            within = mean(1.0 if abs(q - 1.0) <= 0.3 else 0.0 for q in ratios)
            sp = sorted(x["spacing"] / clean[c["model"]] for c, x in rows if c["model"] in clean)
            print("| %s | %s | %d | %s | %s - %s | %s | %s |" % (
                source, pct(level), len(rows), fmt(ratios[len(ratios) // 2], 2),
                fmt(ratios[int(0.05 * (len(ratios) - 1))], 2), fmt(ratios[int(0.95 * (len(ratios) - 1))], 2),
                fmt(within, 3), fmt(sp[len(sp) // 2], 2) if sp else "-"))


def skeleton_table(manifest, res, method, subset):
    print("\nSkeleton and semantic graph of %s's parts on the part-built shapes: the core part "
          "(its most common true part) and the limb count (leaf nodes) of the clean cloud, kept "
          "on how many noisy clouds\n" % method)
    r = res[method]
    levels = [l for l in UNIFORM_LEVELS if l > 0]
    print("| shape | clean: core, limbs | " + " | ".join("%s core, limbs kept" % pct(l) for l in levels) + " |")
    print("| --- " * (len(levels) + 2) + "|")
    shapes = sorted({m["model"] for m in manifest.values() if m["source"] == "shape"})
    totals = defaultdict(lambda: [0, 0, 0])
    for s in shapes:
        clean = [c for c in select(manifest, subset, kind="uniform", model=s, level=0.0) if c["name"] in r]
        if not clean:
            continue
        c0 = r[clean[0]["name"]]
        line = "| %s | %d, %d |" % (s, c0["core"], c0["limbs"])
        for l in levels:
            rows = [r[c["name"]] for c in select(manifest, subset, kind="uniform", model=s, level=l) if c["name"] in r]
            core = sum(1 for x in rows if x["core"] == c0["core"])
            limbs = sum(1 for x in rows if x["limbs"] == c0["limbs"])
            totals[l][0] += core
            totals[l][1] += limbs
            totals[l][2] += len(rows)
            line += " %d/%d, %d/%d |" % (core, len(rows), limbs, len(rows))
        print(line)
    print("| all | |" + "".join(" %d/%d, %d/%d |" % (t[0], t[2], t[1], t[2]) for t in (totals[l] for l in levels)))


def category_table(manifest, res, methods, subset):
    print("\nPer category, uniform noise (1-RI; mean over models and seeds)\n")
    levels = [0.0, 0.005, 0.01]
    head = "| category |" + "".join(" %s %s |" % (m, pct(l)) for l in levels for m in methods)
    print(head)
    print("| --- " * (head.count("|") - 1) + "|")
    cats = sorted({m["category"] for m in manifest.values() if m["source"] == "psb"},
                  key=lambda c: min(int(m["model"]) for m in manifest.values() if m["category"] == c))
    for cat in cats:
        line = "| %s |" % cat
        for l in levels:
            for m in methods:
                cell = Cell(select(manifest, subset, kind="uniform", source="psb", category=cat, level=l), res[m])
                line += " %s |" % (fmt(cell.value()) if cell.n else "-")
        print(line)


def clean_table(manifest, res, methods, subset):
    print("\nClean PSB clouds (no noise, seed 1: the shared 10k-point clouds), each method "
          "against %s on the same clouds\n" % methods[0])
    clouds = select(manifest, subset, kind="uniform", source="psb", level=0.0)
    print("| method | clouds | 1-RI | parts | vs %s: mean difference | better / same / worse |" % methods[0])
    print("| --- | --- | --- | --- | --- | --- |")
    base = res[methods[0]]
    for m in methods:
        both = [c for c in clouds if c["name"] in res[m] and c["name"] in base]
        if not both:
            continue
        v = [res[m][c["name"]]["rand_error"] for c in both]
        b = [base[c["name"]]["rand_error"] for c in both]
        d = [x - y for x, y in zip(v, b)]
        counts = "%d / %d / %d" % (sum(1 for x in d if x < -1e-9), sum(1 for x in d if abs(x) <= 1e-9),
                                   sum(1 for x in d if x > 1e-9))
        print("| %s | %d | %s | %s | %s | %s |" % (
            m, len(both), fmt(mean(v)), fmt(mean(res[m][c["name"]]["parts"] for c in both), 2),
            "-" if m == methods[0] else "%+.4f" % mean(d), "-" if m == methods[0] else counts))


def ablation_table(manifest, res, base, others, subset, source, levels):
    """One row per method: 1-RI per level against base on the clouds both have, the mean over
    the levels shown, parts at the highest level, and on part-built shapes the share of clouds
    whose every true part is found (IoU >= 0.8)."""
    label = "PSB" if source == "psb" else "part-built"
    print("\nAblation on the uniform %s clouds (1-RI; the difference to %s in brackets, "
          "negative = the change helps)\n" % (label, base))
    shown = [l for l in levels if select(manifest, subset, kind="uniform", source=source, level=l)]
    last = shown[-1] if shown else None
    iou = source == "shape"
    print("| run | " + " | ".join(pct(l) for l in shown) + " | mean | parts at %s |" % pct(last)
          + (" all parts IoU >= 0.8 |" if iou else ""))
    print("| --- " * (len(shown) + 3 + iou) + "|")
    for m in [base] + others:
        line = "| %s |" % m
        total, total_base, found = [], [], []
        for l in shown:
            clouds = select(manifest, subset, kind="uniform", source=source, level=l)
            both = [c for c in clouds if c["name"] in res[m] and c["name"] in res[base]]
            if not both:
                line += " - |"
                continue
            v = mean(res[m][c["name"]]["rand_error"] for c in both)
            b = mean(res[base][c["name"]]["rand_error"] for c in both)
            total.append(v)
            total_base.append(b)
            found += [res[m][c["name"]]["worst_iou"] >= 0.8 for c in both]
            line += " %s%s |" % (fmt(v), "" if m == base else " (%+.3f)" % (v - b))
        partial = " (%d of %d levels)" % (len(total), len(shown)) if len(total) < len(shown) else ""
        tm, tb = mean(total), mean(total_base)
        parts = Cell(select(manifest, subset, kind="uniform", source=source, level=last), res[m])
        line += " %s%s%s | %s |" % (fmt(tm), "" if m == base else " (%+.3f)" % (tm - tb), partial,
                                    fmt(parts.value("parts"), 2) if parts.n else "-")
        if iou:
            line += " %s |" % (fmt(mean(found), 2) if found else "-")
        print(line)


def cv_table(manifest, res, names, subset):
    print("\nOut-of-fold choice among %s (4 folds by category position; criterion: mean 1-RI "
          "over the uniform PSB clouds from 0 to 1 %%)\n" % ", ".join(names))
    levels = [l for l in UNIFORM_LEVELS if l <= 0.01]

    def score(m, folds, level=None):
        vals = []
        for l in ([level] if level is not None else levels):
            cl = [c for c in select(manifest, subset, kind="uniform", source="psb", level=l)
                  if c["fold"] in folds and c["name"] in res[m]]
            if cl:  # a level the data set was not made with counts for nothing
                vals.append(mean(res[m][c["name"]]["rand_error"] for c in cl))
        return mean(vals)

    chosen = {}
    print("| fold | chosen | its training score |")
    print("| --- | --- | --- |")
    for f in (1, 2, 3, 4):
        train = {1, 2, 3, 4} - {f}
        best = min(names, key=lambda m: score(m, train))
        chosen[f] = best
        print("| %d | %s | %s |" % (f, best, fmt(score(best, train))))
    whole = min(names, key=lambda m: score(m, {1, 2, 3, 4}))
    print("\nThe whole split (the default's choice): %s, %s; %s" % (
        whole, fmt(score(whole, {1, 2, 3, 4}), 4),
        ", ".join("%s %s" % (m, fmt(score(m, {1, 2, 3, 4}), 4)) for m in names)))
    print("\n| noise | out-of-fold 1-RI | parts |")
    print("| --- | --- | --- |")
    for l in UNIFORM_LEVELS:
        vals, parts = [], []
        for c in select(manifest, subset, kind="uniform", source="psb", level=l):
            m = chosen.get(c["fold"])
            if m and c["name"] in res[m]:
                vals.append(res[m][c["name"]]["rand_error"])
                parts.append(res[m][c["name"]]["parts"])
        print("| %s | %s | %s |" % (pct(l), fmt(mean(vals)), fmt(mean(parts), 2)))


def main(argv):
    args = [a for a in argv[1:]]
    if len(args) < 2 or "-h" in args or "--help" in args:
        print(__doc__)
        return 0 if ("-h" in args or "--help" in args) else 1
    data, results = args[0], args[1]
    opts = {"--methods": "sdau,cpc", "--subset": "all", "--ablation": "", "--cv": "",
            "--max-seed": "0", "--max-position": "0", "--source": "psb", "--levels": "",
            "--sections": "uniform,shapes,scans,estimate,skeleton,category,clean,ablation,cv"}
    rest = args[2:]
    while rest:
        k = rest.pop(0)
        if k not in opts or not rest:
            print("Error: unknown option or missing value: %s" % k, file=sys.stderr)
            return 1
        opts[k] = rest.pop(0)
    for k in ("seed", "position"):
        if int(opts["--max-" + k]) > 0:
            LIMITS[k] = int(opts["--max-" + k])
    manifest = read_manifest(data)
    methods = [m for m in opts["--methods"].split(",") if m]
    wanted = set(methods)
    base, others = None, []
    if opts["--ablation"]:
        base, rest_ = opts["--ablation"].split(":")
        others = [m for m in rest_.split(",") if m]
        wanted |= {base, *others}
    cv = [m for m in opts["--cv"].split(",") if m]
    wanted |= set(cv)
    res = {m: read_results(results, m) for m in wanted}
    sections = set(opts["--sections"].split(","))
    subset = opts["--subset"]
    if "uniform" in sections:
        uniform_table(manifest, res, methods, subset, "psb",
                      "PSB dev clouds, uniform Gaussian noise (%s)" % selection(subset))
    if "shapes" in sections:
        uniform_table(manifest, res, methods, subset, "shape", "Part-built shapes, uniform Gaussian noise")
    if "scans" in sections:
        scans_table(manifest, res, methods, subset)
    if "estimate" in sections:
        estimate_table(manifest, res, methods[0], subset)
    if "skeleton" in sections:
        skeleton_table(manifest, res, methods[0], subset)
    if "category" in sections:
        category_table(manifest, res, methods, subset)
    if "clean" in sections:
        clean_table(manifest, res, methods, subset)
    if "ablation" in sections and base:
        levels = UNIFORM_LEVELS
        if opts["--levels"]:
            levels = [float(l) for l in opts["--levels"].split(",")]
        ablation_table(manifest, res, base, others, subset, opts["--source"], levels)
    if "cv" in sections and cv:
        cv_table(manifest, res, cv, subset)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
