#!/usr/bin/env python3
"""Adds new scenarios to tests/golden/results.json without re-running the old ones.

    scripts/merge-golden.py GOLDEN PARTIAL [--out FILE]

PARTIAL is the results.json of `dynobs bench DIR --detector both` on a folder holding only the
new scenario files. Its scenario lines (one object a line, as SuiteResultsJson writes them) are
added to GOLDEN's three lists (the summary and the two variants), sorted by name; GOLDEN's own
scenario objects are kept byte for byte (only a list's closing "]," moves to its new last line).
A name already in GOLDEN is an error: a changed scenario needs scripts/update-golden.sh.

The totals are recomputed from the merged scenario lines as SuiteTotalOf
(src/dynobs/report/suite_report.cpp) computes them from its results: counts summed, MOTA and the
rates from the summed counts, MOTP from the summed distances (motp x matches: a full run sums
the unrounded distances, so its last digit may differ), static precision
from the summed inliers (round(precision x points)), velocity RMSE from the summed squared errors
(rmse^2 x matches: every MOT match has a velocity), Hz as the mean. Before writing, the script
recomputes GOLDEN's and PARTIAL's own totals the same way and stops unless they equal the stored
ones, field by field. Two fields are medians over every frame of the suite, which the scenario
lines do not hold: median_latency_ms and timing_ms stay GOLDEN's (timings, which the golden test
ignores).
"""
import argparse
import json
import math
import sys

KEYS = ["num_scenarios", "num_frames", "num_gt", "num_matches", "num_misses",
        "num_false_positives", "num_switches", "mota", "motp", "fn_rate", "fp_rate",
        "mismatch_rate", "static_precision", "num_static_points", "velocity_rmse", "hz"]


def number(v):
    """JsonNumber (io/number_text.hpp): std::to_chars' shortest round trip, null if undefined."""
    if v is None or not math.isfinite(v):
        return "null"
    if isinstance(v, int) or (float(v).is_integer() and abs(v) < 1e15):
        return str(int(v))
    text = repr(float(v))
    if "e" in text:  # Python 1e-05 and to_chars 1e-05 agree; 1e+16 needs the sign
        mantissa, exponent = text.split("e")
        sign = "-" if exponent.startswith("-") else "+"
        text = mantissa + "e" + sign + exponent.lstrip("+-").rjust(2, "0")
    return text


def ratio(n, d):
    return n / d if d > 0 else None


def totals(rows):
    """SuiteTotalOf over scenario objects, in their order (sums in the same order as C++)."""
    t = {"num_scenarios": len(rows)}
    for k in KEYS[1:7]:
        t[k] = sum(r[k] for r in rows)
    cost = points = inliers = velocity_sq = velocity_n = 0
    hz = 0.0
    for r in rows:
        if r["motp"] is not None:
            cost += r["motp"] * r["num_matches"]
        if r["static_precision"] is not None:
            points += r["num_static_points"]
            inliers += math.floor(r["static_precision"] * r["num_static_points"] + 0.5)
        if r["velocity_rmse"] is not None:
            velocity_sq += r["velocity_rmse"] ** 2 * r["num_matches"]
            velocity_n += r["num_matches"]
        hz += r["hz"]
    gt = float(t["num_gt"])
    t["mota"] = ratio(gt - t["num_misses"] - t["num_false_positives"] - t["num_switches"], gt)
    t["motp"] = ratio(cost, t["num_matches"])
    t["fn_rate"] = ratio(t["num_misses"], gt)
    t["fp_rate"] = ratio(t["num_false_positives"], gt)
    t["mismatch_rate"] = ratio(t["num_switches"], gt)
    t["static_precision"] = ratio(float(inliers), float(points))
    t["num_static_points"] = points
    t["velocity_rmse"] = math.sqrt(velocity_sq / velocity_n) if velocity_n > 0 else None
    t["hz"] = hz / len(rows) if rows else 0.0
    return t


def check_totals(label, rows, stored):
    """Stops unless the recomputed totals print as the stored ones (to_chars digits)."""
    mine = totals(rows)
    for k in KEYS:
        if number(mine[k]) != number(stored[k]):
            sys.exit(f"merge-golden: {label}: recomputed {k} {number(mine[k])} is not the stored "
                     f"{number(stored[k])}; the recomputation no longer matches SuiteTotalOf")


def lists(results):
    """The three scenario lists in file order: the summary, then each variant's."""
    return [results["scenarios"]] + [v["scenarios"] for v in results["variants"]]


def scenario_lines(text):
    """Per list, the scenario objects' text (one a line), in file order."""
    out, current = [], None
    for line in text.split("\n"):
        stripped = line.strip()
        if stripped.startswith('{"name": "'):
            current.append(stripped[: stripped.rindex("}") + 1])
        elif stripped.endswith('"scenarios": ['):
            current = []
            out.append(current)
    return out


def total_json(t, timing_text, latency):
    fields = ", ".join(f'"{k}": {number(t[k])}' for k in KEYS)
    return "{" + fields + f', "median_latency_ms": {latency}, "timing_ms": {timing_text}}}'


def timing_texts(text):
    """Per total in file order: (median_latency_ms text, timing_ms object text)."""
    out, at = [], 0
    while (at := text.find('"median_latency_ms": ', text.find('"total": {', at))) != -1:
        latency = text[at + 21: text.index(",", at)]
        start = text.index('"timing_ms": ', at) + 13
        out.append((latency, text[start: text.index("}", start) + 1]))
        at = start
    return out


def merge(golden_text, partial_text):
    golden, partial = json.loads(golden_text), json.loads(partial_text)
    for label, results in (("golden", golden), ("partial", partial)):
        stored = [results["total"]] + [v["total"] for v in results["variants"]]
        for rows, total in zip(lists(results), stored):
            check_totals(label, rows, total)
    old_names = {r["name"] for r in golden["scenarios"]}
    clash = sorted(old_names & {r["name"] for r in partial["scenarios"]})
    if clash:
        sys.exit(f"merge-golden: already in the golden file: {', '.join(clash)}")
    merged_rows = [sorted(a + b, key=lambda r: r["name"]) for a, b in
                   zip(lists(golden), lists(partial))]
    merged_lines = [sorted(a + b, key=lambda line: json.loads(line)["name"]) for a, b in
                    zip(scenario_lines(golden_text), scenario_lines(partial_text))]
    timings = timing_texts(golden_text)
    new_totals = [total_json(totals(rows), t, lat) for rows, (lat, t) in
                  zip(merged_rows, timings)]
    out = '{"scenarios": [\n  ' + ",\n  ".join(merged_lines[0]) + "],\n"
    out += '"total": ' + new_totals[0] + ',\n"variants": ['
    for i, v in enumerate(golden["variants"]):
        out += (",\n  " if i else "\n  ") + '{"label": "' + v["label"] + '", "scenarios": ['
        out += "\n    " + ",\n    ".join(merged_lines[i + 1]) + "],\n"
        out += '  "total": ' + new_totals[i + 1] + "}"
    return out + "]}\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("golden")
    parser.add_argument("partial")
    parser.add_argument("--out", help="where to write (default: over GOLDEN)")
    args = parser.parse_args()
    text = merge(open(args.golden).read(), open(args.partial).read())
    json.loads(text)  # well-formed
    open(args.out or args.golden, "w").write(text)
    print(f"merge-golden: wrote {args.out or args.golden}")


if __name__ == "__main__":
    main()
