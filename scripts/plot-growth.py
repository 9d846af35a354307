#!/usr/bin/env python3
"""Growth curves of docs/PERFORMANCE.md as SVG line plots, from Google Benchmark JSON.

    build/dynobs_bench --benchmark_filter='VsPeople|VsImageSize' --benchmark_repetitions=3 \
        --benchmark_report_aggregates_only=true --benchmark_out=growth.json
    scripts/plot-growth.py growth.json docs/images

writes OUT_DIR/growth_people.svg (BM_PipelineCoreVsPeople: ms per frame against the number of
people) and OUT_DIR/growth_image_size.svg (BM_PipelineVsImageSize: ms per frame against the
pixel count), medians of the repetitions, with a dashed line through the origin and the first
point for reference (linear growth). Standard library only.
"""
import json
import sys


def medians(path, prefix):
    """{argument tuple: median real time in ms} of the benchmarks named prefix/..."""
    runs = json.load(open(path))["benchmarks"]
    out = {}
    for b in runs:
        name = b.get("run_name", b["name"])
        if not name.startswith(prefix + "/") or b.get("aggregate_name", "median") != "median":
            continue
        args = tuple(int(a) for a in name.split("/")[1:] if a.isdigit())
        scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b.get("time_unit", "ns")]
        out[args] = b["real_time"] * scale
    return out


def svg_plot(points, title, xlabel, ylabel, labels, path, linear_from_origin):
    w, h, left, bottom, top, right = 520, 340, 70, 50, 40, 20
    xs = [p[0] for p in points]
    ys = [p[1] for p in points]
    xmax = max(xs) * 1.05 or 1.0
    ymax = max(ys) * 1.15 or 1.0
    sx = lambda x: left + (w - left - right) * x / xmax
    sy = lambda y: h - bottom - (h - bottom - top) * y / ymax
    e = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" '
         'font-family="sans-serif" font-size="12">' % (w, h),
         '<rect width="100%" height="100%" fill="white"/>',
         '<text x="%d" y="22" font-size="14">%s</text>' % (left, title),
         '<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (left, h - bottom, w - right, h - bottom),
         '<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (left, top, left, h - bottom),
         '<text x="%d" y="%d" text-anchor="middle">%s</text>' % ((left + w - right) / 2, h - 12, xlabel),
         '<text x="16" y="%d" transform="rotate(-90 16 %d)" text-anchor="middle">%s</text>'
         % ((top + h - bottom) / 2, (top + h - bottom) / 2, ylabel)]
    for i in range(6):
        y = ymax * i / 5
        e.append('<text x="%d" y="%.1f" text-anchor="end">%.1f</text>' % (left - 6, sy(y) + 4, y))
        e.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#ddd"/>' % (left, sy(y), w - right, sy(y)))
    if linear_from_origin and xs[0] > 0:
        slope = ys[0] / xs[0]
        e.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="gray" stroke-dasharray="4 4"/>'
                 % (sx(0), sy(0), sx(xmax), sy(min(slope * xmax, ymax))))
    e.append('<polyline fill="none" stroke="#c03030" stroke-width="2" points="%s"/>'
             % " ".join("%.1f,%.1f" % (sx(x), sy(y)) for x, y in points))
    for (x, y), label in zip(points, labels):
        e.append('<circle cx="%.1f" cy="%.1f" r="3.5" fill="#c03030"/>' % (sx(x), sy(y)))
        e.append('<text x="%.1f" y="%.1f" text-anchor="middle">%s</text>' % (sx(x), sy(y) - 9, label))
        e.append('<text x="%.1f" y="%d" text-anchor="middle">%s</text>' % (sx(x), h - bottom + 16, label.split(":")[0]))
    e.append("</svg>")
    open(path, "w").write("\n".join(e) + "\n")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    path, out = sys.argv[1], sys.argv[2]
    people = sorted(medians(path, "BM_PipelineCoreVsPeople").items())
    sizes = sorted(medians(path, "BM_PipelineVsImageSize").items(), key=lambda kv: kv[0][0] * kv[0][1])
    if not people or not sizes:
        sys.exit("%s: no BM_PipelineCoreVsPeople or BM_PipelineVsImageSize medians" % path)
    svg_plot([(a[0], ms) for a, ms in people], "Pipeline core (after matching) vs people in the scene",
             "people N", "ms per frame (median)", ["%d: %.1f" % (a[0], ms) for a, ms in people],
             out + "/growth_people.svg", False)
    svg_plot([(a[0] * a[1] / 1e3, ms) for a, ms in sizes], "Whole pipeline vs image size",
             "pixels per image [thousands]", "ms per frame (median)",
             ["%dx%d: %.1f" % (a[0], a[1], ms) for a, ms in sizes], out + "/growth_image_size.svg", True)


if __name__ == "__main__":
    main()
