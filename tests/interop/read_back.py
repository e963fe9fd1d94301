"""What one tool reads back of each file hyperslice writes: run as `python3 read_back.py vtk
DIR`, `python3 read_back.py meshio DIR` or `pvpython read_back.py paraview DIR`, after
tests/interop/test_interop.py wrote DIR's files. Prints one JSON object: per file, the points
and cells the tool found and the names of the arrays that survived (point data, cell data,
field data, as the tool names them), or the error it gave. No assertions here: the driver
compares, and makes the README's table from the three tools' answers."""
import json
import os
import sys

FILES = ["section.vtp", "section_raw.vtp", "crossings.vtp", "sweep.pvd", "section.pvtp", "section.ply",
         "crossings_crossings.ply", "section.obj", "crossings.obj", "sweep.glb", "complex.vtu", "complex_raw.vtu"]


def names(data):
    return sorted(data.GetArrayName(k) or "" for k in range(data.GetNumberOfArrays()))


def vtk_dataset(vtk, path):
    readers = {".vtp": vtk.vtkXMLPolyDataReader, ".vtu": vtk.vtkXMLUnstructuredGridReader, ".ply": vtk.vtkPLYReader,
               ".obj": vtk.vtkOBJReader, ".pvtp": vtk.vtkXMLPPolyDataReader}
    ext = os.path.splitext(path)[1]
    if ext == ".glb":
        r = vtk.vtkGLTFReader()
        r.SetFileName(path)
        r.Update()
        blocks = r.GetOutput()
        it = blocks.NewIterator()
        it.InitTraversal()
        return it.GetCurrentDataObject() if not it.IsDoneWithTraversal() else None
    if ext not in readers:
        raise RuntimeError("no VTK reader for " + ext)
    r = readers[ext]()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def describe(ds, extra=None):
    out = {"points": ds.GetNumberOfPoints(), "cells": ds.GetNumberOfCells(), "point_data": names(ds.GetPointData()),
           "cell_data": names(ds.GetCellData()), "field_data": names(ds.GetFieldData())}
    if extra:
        out.update(extra)
    return out


def with_vtk(d):
    import vtk
    vtk.vtkObject.GlobalWarningDisplayOff()
    result = {}
    for f in FILES:
        if f.endswith(".pvd"):
            result[f] = {"error": "VTK has no .pvd reader (ParaView's)"}
            continue
        try:
            ds = vtk_dataset(vtk, os.path.join(d, f))
            result[f] = describe(ds) if ds is not None else {"error": "no data"}
        except Exception as e:  # noqa: BLE001 (what the tool says is the answer)
            result[f] = {"error": str(e)[:200]}
    return result


def with_meshio(d):
    import meshio
    result = {}
    for f in FILES:
        try:
            m = meshio.read(os.path.join(d, f))
            result[f] = {"points": len(m.points), "cells": sum(len(c.data) for c in m.cells),
                         "point_data": sorted(m.point_data), "cell_data": sorted(m.cell_data),
                         "field_data": sorted(m.field_data)}
        except BaseException as e:  # noqa: BLE001 (meshio raises SystemExit on some files)
            result[f] = {"error": (type(e).__name__ + ": " + str(e))[:200]}
    return result


def with_paraview(d):
    from paraview import servermanager
    from paraview.simple import OpenDataFile, UpdatePipeline
    result = {}
    for f in FILES:
        try:
            src = OpenDataFile(os.path.join(d, f))
            if src is None:
                raise RuntimeError("ParaView has no reader for it")
            times = list(getattr(src, "TimestepValues", []) or [])
            UpdatePipeline(time=times[0] if times else None, proxy=src)
            ds = servermanager.Fetch(src)
            if ds.IsA("vtkMultiBlockDataSet") or ds.IsA("vtkPartitionedDataSetCollection"):
                it = ds.NewIterator()
                it.InitTraversal()
                ds = it.GetCurrentDataObject()
            result[f] = describe(ds, {"times": len(times)} if times else None)
        except Exception as e:  # noqa: BLE001
            result[f] = {"error": str(e)[:200]}
    return result


if __name__ == "__main__":
    tool, folder = sys.argv[1], sys.argv[2]
    answer = {"vtk": with_vtk, "meshio": with_meshio, "paraview": with_paraview}[tool](folder)
    sys.stdout.write("HS-READ-BACK " + json.dumps(answer) + "\n")
