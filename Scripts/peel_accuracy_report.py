"""Turn BenchPeelAccuracy's CSV into the accuracy report's tables and plot.

    xvfb-run -a /usr/bin/python3 Scripts/peel_accuracy_report.py \\
        docs/accuracy/peel_accuracy.csv docs/ACCURACY.md docs/accuracy/error_vs_time.png

It rewrites the part of the Markdown file between the markers
"<!-- results begin -->" and "<!-- results end -->" (the rest, the reading
of the results, is written by hand) and draws image error against frame
time with VTK's charts (no other plotting package is needed). Each
configuration's figures are the means over the scenes (errors) and the
medians over the scenes (time ratios); the CSV has every scene.
"""

import csv
import statistics
import sys
from collections import OrderedDict

BEGIN = "<!-- results begin -->"
END = "<!-- results end -->"


def load(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def aggregate(rows):
    """(configuration, distance) -> figures over the scenes, in CSV order."""
    groups = OrderedDict()
    for row in rows:
        groups.setdefault((row["configuration"], float(row["sample_distance"])), []).append(row)
    table = OrderedDict()
    for key, group in groups.items():
        def mean(name):
            return statistics.fmean(float(r[name]) for r in group)

        def median(name):
            return statistics.median(float(r[name]) for r in group)

        table[key] = {
            "mode": group[0]["mode"],
            "scenes": len(group),
            "rmse_ref": mean("rmse_ref"),
            "max_ref": max(int(r["max_ref"]) for r in group),
            "psnr_ref": mean("psnr_ref"),
            "rmse_cpu": mean("rmse_cpu"),
            "rmse_same": mean("rmse_analytic_same_distance"),
            "max_same": max(int(r["max_analytic_same_distance"]) for r in group),
            "time_same": median("time_vs_stock_same_distance"),
            "time_unit": median("time_vs_stock_1voxel"),
        }
    return table


def pareto(table):
    """Peel configurations that no other one beats in both time and error."""
    # Errors that agree to 0.01 (8-bit units) count as equal.
    points = [(k, v, round(v["rmse_ref"], 2)) for k, v in table.items() if v["mode"] != "stock"]
    front = []
    for key, v, e in points:
        dominated = any(
            w["time_unit"] <= v["time_unit"] and f <= e
            and (w["time_unit"] < v["time_unit"] or f < e)
            for other, w, f in points if other != key)
        if not dominated:
            front.append((key, v))
    return sorted(front, key=lambda kv: kv[1]["time_unit"])


def markdown(rows, table):
    scenes = list(OrderedDict.fromkeys(r["scene"] for r in rows))
    out = [BEGIN, "",
           f"Scenes: {', '.join(scenes)}. Errors are means over the scenes, in 8-bit units "
           "over all RGB channels of the image (max: the largest over the scenes); times are "
           "medians over the scenes of each scene's median frame time, as ratios to the stock "
           "mapper in the same run.", "",
           "| configuration | sample distance (voxels) | RMSE vs ref | max vs ref | PSNR vs ref "
           "(dB) | RMSE vs CPU ref | RMSE vs analytic, same distance | max vs analytic, same "
           "distance | time / stock, same distance | time / stock at 1 voxel |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for (name, distance), v in table.items():
        out.append(f"| {name} | {distance:g} | {v['rmse_ref']:.3f} | {v['max_ref']} | "
                   f"{v['psnr_ref']:.2f} | {v['rmse_cpu']:.3f} | {v['rmse_same']:.3f} | "
                   f"{v['max_same']} | {v['time_same']:.2f} | {v['time_unit']:.2f} |")
    out += ["", "Pareto front (no other peel configuration is both faster and more accurate):",
            ""]
    for (name, distance), v in pareto(table):
        out.append(f"- {name} at {distance:g} voxel: time {v['time_unit']:.2f} "
                   f"(stock at 1 voxel = 1), RMSE {v['rmse_ref']:.3f}")
    out += ["", END]
    return "\n".join(out)


def write_markdown(path, text):
    with open(path) as f:
        document = f.read()
    start, end = document.find(BEGIN), document.find(END)
    if start < 0 or end < start:
        raise SystemExit(f"error: {path} has no '{BEGIN}' ... '{END}' section")
    with open(path, "w") as f:
        f.write(document[:start] + text + document[end + len(END):])


# Drawn series: the families that tell the story, one line through the
# sample distances each.
SERIES = [
    ("stock (no peel)", (0.55, 0.55, 0.55)),
    ("template 16 binary", (0.95, 0.6, 0.3)),
    ("template 64 binary", (0.85, 0.2, 0.1)),
    ("template 256 binary", (0.5, 0.1, 0.05)),
    ("template 16 smooth", (0.4, 0.7, 0.95)),
    ("template 64 smooth", (0.1, 0.4, 0.85)),
    ("template 256 smooth", (0.05, 0.15, 0.45)),
    ("analytic", (0.1, 0.65, 0.2)),
    ("CPU 64 binary + stock", (0.6, 0.2, 0.7)),
]


def plot(table, path):
    from vtkmodules.vtkChartsCore import vtkAxis, vtkChart, vtkChartXY
    from vtkmodules.vtkCommonCore import vtkFloatArray
    from vtkmodules.vtkCommonDataModel import vtkTable
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingContext2D import vtkPen
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    from vtkmodules.vtkViewsContext2D import vtkContextView
    import vtkmodules.vtkRenderingContextOpenGL2  # noqa: F401 (context rendering)
    import vtkmodules.vtkRenderingFreeType  # noqa: F401 (text)
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

    view = vtkContextView()
    view.GetRenderer().SetBackground(1.0, 1.0, 1.0)
    window = view.GetRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(900, 600)
    chart = vtkChartXY()
    view.GetScene().AddItem(chart)
    chart.SetShowLegend(True)
    chart.SetTitle("Peel image error against frame time; along each line, sample distances "
                   "2, 1, 0.5, 0.25 voxels from left to right")
    bottom = chart.GetAxis(vtkAxis.BOTTOM)
    bottom.SetTitle("frame time / stock mapper's frame time at 1 voxel (log)")
    bottom.SetLogScale(True)
    left = chart.GetAxis(vtkAxis.LEFT)
    left.SetTitle("RMSE vs reference, 8-bit units (log)")
    left.SetLogScale(True)
    keep = []
    for name, colour in SERIES:
        points = sorted((v["time_unit"], v["rmse_ref"], d) for (n, d), v in table.items()
                        if n == name)
        if not points:
            continue
        data = vtkTable()
        x, y = vtkFloatArray(), vtkFloatArray()
        x.SetName("time " + name)
        y.SetName(name)
        data.AddColumn(x)
        data.AddColumn(y)
        data.SetNumberOfRows(len(points))
        for i, (t, e, _) in enumerate(points):
            data.SetValue(i, 0, t)
            data.SetValue(i, 1, max(e, 1e-3))
        line = chart.AddPlot(vtkChart.LINE)
        line.SetInputData(data, 0, 1)
        line.SetColor(*(int(255 * c) for c in colour), 255)
        line.SetWidth(2.0)
        if name == "stock (no peel)":
            line.GetPen().SetLineType(vtkPen.DASH_LINE)
        keep.append(data)
    view.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetInputConnection(grab.GetOutputPort())
    writer.SetFileName(path)
    writer.Write()


def main(argv):
    if len(argv) != 4:
        raise SystemExit(__doc__)
    rows = load(argv[1])
    if not rows:
        raise SystemExit(f"error: no rows in {argv[1]}")
    table = aggregate(rows)
    write_markdown(argv[2], markdown(rows, table))
    plot(table, argv[3])
    print(f"wrote {argv[2]} and {argv[3]}")


if __name__ == "__main__":
    main(sys.argv)
