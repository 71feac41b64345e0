"""Render a slidebeam ParaView series (.pvd) to PNG with ParaView's pvbatch.

Run as:  xvfb-run -a pvbatch tools/render.py SERIES.pvd -o out.png [options]

  --overlay            draw the configurations of many frames on one picture,
                       coloured from blue (first) to red (last)   [default]
  --every K            with --overlay: every K-th frame (default 1)
  --frame N            render frame N only (coloured by --color)
  --color ARRAY        point array to colour a single frame by (default domain)
  --size W H           image size in pixels (default 1200 600)
"""
import argparse
import os
import sys

try:
    from paraview.simple import (ColorBy, ForceTime, GetActiveViewOrCreate, GetColorTransferFunction,
                                 PVDReader, Render, ResetCamera, SaveScreenshot, Show)
except ImportError:
    sys.exit("render.py: run it with ParaView's pvbatch: xvfb-run -a pvbatch tools/render.py ...")


def blue_to_red(s):
    return [s, 0.1, 1.0 - s]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("pvd")
    ap.add_argument("-o", "--output", default="render.png")
    ap.add_argument("--overlay", action="store_true")
    ap.add_argument("--every", type=int, default=1)
    ap.add_argument("--frame", type=int)
    ap.add_argument("--color", default="domain")
    ap.add_argument("--size", type=int, nargs=2, default=[1200, 600])
    a = ap.parse_args()
    if not os.path.exists(a.pvd):
        sys.exit(f"render.py: {a.pvd}: no such file")
    reader = PVDReader(FileName=a.pvd)
    times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
    if isinstance(reader.TimestepValues, float):
        times = [reader.TimestepValues]
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = a.size
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.Background = [1, 1, 1]
    try:
        view.OrientationAxesVisibility = 0
    except AttributeError:
        pass
    if a.frame is not None:
        if not 0 <= a.frame < len(times):
            sys.exit(f"render.py: frame {a.frame} out of range 0..{len(times) - 1}")
        ft = ForceTime(Input=reader, ForcedTime=times[a.frame], IgnorePipelineTime=1)
        d = Show(ft, view)
        d.LineWidth = 3
        ColorBy(d, ("CELLS" if a.color in ("domain", "object", "N", "Q", "M") else "POINTS", a.color))
        d.SetScalarBarVisibility(view, True)
    else:
        chosen = times[:: max(1, a.every)]
        for i, t in enumerate(chosen):
            ft = ForceTime(Input=reader, ForcedTime=t, IgnorePipelineTime=1)
            d = Show(ft, view)
            d.ColorArrayName = ["POINTS", ""]
            d.AmbientColor = d.DiffuseColor = blue_to_red(i / max(1, len(chosen) - 1))
            d.LineWidth = 2
    view.CameraPosition = [0, 0, 10]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 1, 0]
    ResetCamera(view)
    Render(view)
    SaveScreenshot(a.output, view, ImageResolution=a.size)
    print(a.output)


main()
