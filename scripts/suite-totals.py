#!/usr/bin/env python3
"""Totals of a part of the scenario suite from `dynobs bench`'s results.json, summed from the
scenarios' counts as the report's own total row is (docs/evaluation.md): e.g. the twelve
scenarios of the first suite (01-12) beside the ten added by issue 16 (13-22).

usage: scripts/suite-totals.py RESULTS_JSON [FIRST LAST]   (scenario numbers, default 1 99)
"""
import json
import sys


def rate(n, d):
    return "n/a" if d == 0 else "%.1f %%" % (100.0 * n / d)


def main():
    if len(sys.argv) not in (2, 4):
        sys.exit(__doc__)
    first, last = (int(sys.argv[2]), int(sys.argv[3])) if len(sys.argv) == 4 else (1, 99)
    with open(sys.argv[1]) as f:
        results = json.load(f)
    print("| variant | ground truth | scenarios | GT positions | MOTA | FN rate | FP rate | switches |")
    print("|---|---|---|---|---|---|---|---|")
    for variant in results["variants"]:
        chosen = [s for s in variant["scenarios"] if first <= int(s["name"][:2]) <= last]
        for label, pick in (("all agents", lambda s: s), ("moving agents", lambda s: s["moving"])):
            gt = sum(pick(s)["num_gt"] for s in chosen)
            fn = sum(pick(s)["num_misses"] for s in chosen)
            fp = sum(pick(s)["num_false_positives"] for s in chosen)
            sw = sum(pick(s)["num_switches"] for s in chosen)
            mota = "n/a" if gt == 0 else "%.1f %%" % (100.0 * (1.0 - (fn + fp + sw) / gt))
            print("| %s | %s | %d | %d | %s | %s | %s | %d |" % (
                variant["label"], label, len(chosen), gt, mota, rate(fn, gt), rate(fp, gt), sw))


if __name__ == "__main__":
    main()
