"""Run by pvpython (tests/ecosystem/test_paraview.py): opens an XDMF file the
way a ParaView user would, reports what it finds as JSON on the last line of
stdout (one report per file) and renders the last frame, coloured by one
array, to a PNG.

    pvpython pv_check.py FILE.xdmf READER COLOUR OUT.png [FILE READER COLOUR PNG ...]
READER: "auto" (OpenDataFile's choice), XDMFReader, Xdmf3ReaderS or Xdmf3ReaderT."""
import json
import os
import sys

from paraview import servermanager as sm
from paraview import simple


def check(path, reader_name, colour, png):
    if reader_name == "auto":
        reader = simple.OpenDataFile(path)
    elif reader_name == "XDMFReader":
        reader = simple.XDMFReader(FileNames=[path])
    else:
        reader = getattr(simple, reader_name)(FileName=[path])

    report = {"reader": reader.GetXMLName(), "times": list(reader.TimestepValues), "frames": []}
    for t in reader.TimestepValues:
        reader.UpdatePipeline(t)
        data = sm.Fetch(reader)
        blocks = []
        it = data.NewIterator()
        it.InitTraversal()
        while not it.IsDoneWithTraversal():
            b = it.GetCurrentDataObject()
            pd, fd = b.GetPointData(), b.GetFieldData()
            blocks.append({
                "points": b.GetNumberOfPoints(),
                "cells": b.GetNumberOfCells(),
                "first": list(b.GetPoint(0)) if b.GetNumberOfPoints() else None,
                "point_arrays": [pd.GetArrayName(k) for k in range(pd.GetNumberOfArrays())],
                "field": {fd.GetArrayName(k): fd.GetArray(k).GetValue(0) for k in range(fd.GetNumberOfArrays())},
            })
            it.GoToNextItem()
        report["frames"].append(blocks)

    view = simple.CreateRenderView()
    view.ViewSize = [320, 240]
    view.ViewTime = reader.TimestepValues[-1]
    shown = simple.Show(reader, view)
    shown.SetRepresentationType("Points")
    simple.ColorBy(shown, ("POINTS", colour, "Magnitude") if colour == "velocity" else ("POINTS", colour))
    shown.RescaleTransferFunctionToDataRange(True, False)
    simple.ResetCamera(view)
    simple.Render(view)
    simple.SaveScreenshot(png, view, ImageResolution=[320, 240])
    return report


args = sys.argv[1:]
print(json.dumps([check(*args[k:k + 4]) for k in range(0, len(args), 4)]), flush=True)
# pvpython 5.11 can abort while tearing down the XDMF 2 reader; all is done by now.
os._exit(0)
