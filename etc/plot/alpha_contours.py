#!/usr/bin/python3
"""Contours of a field (alpha by default: 0.05, 0.5, 0.95) of a 2-D numels run at chosen write times, as a PNG.

    /usr/bin/python3 etc/plot/alpha_contours.py CASE/output OUT.png [INDEX ...] [--field NAME]

Reads CASE/output/case.pvd and the .vtu files it lists (VTK from python3-vtk9).
Any mesh the cases use: the cell values go to the mesh points (VTK's
cell-to-point averaging) and are contoured on the triangles of the cells'
faces in the lowest plane of the 2-D slab, so blocks of any size, holes and
unstructured cells all plot. Bad input (no case.pvd, an index past the last
write time, a field the run did not write) is one line on stderr and exit 2.
"""
import sys
import xml.etree.ElementTree as ET
from pathlib import Path


class PlotError(Exception):
    pass


def read(path, field):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkFiltersCore import vtkCellDataToPointData, vtkTriangleFilter
    from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    import numpy as np

    if not path.is_file():
        raise PlotError(f"{path}: no such file (listed in case.pvd)")
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(path))
    reader.Update()
    grid = reader.GetOutput()
    cells = grid.GetCellData()
    if grid.GetNumberOfCells() == 0:
        raise PlotError(f"{path}: no cells in the file")
    if cells.GetArray(field) is None:
        names = sorted(cells.GetArrayName(i) for i in range(cells.GetNumberOfArrays()))
        raise PlotError(f"{path}: no field \"{field}\" in the file (it has: {', '.join(names) or 'none'}); "
                        f"add it to output.fields or choose one with --field")
    if cells.GetArray(field).GetNumberOfComponents() != 1:
        raise PlotError(f"{path}: \"{field}\" is not a scalar field")
    cells.SetActiveScalars(field)
    toPoints = vtkCellDataToPointData()
    toPoints.SetInputData(grid)
    surface = vtkDataSetSurfaceFilter()
    surface.SetInputConnection(toPoints.GetOutputPort())
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(surface.GetOutputPort())
    triangles.Update()
    mesh = triangles.GetOutput()
    xyz = vtk_to_numpy(mesh.GetPoints().GetData())
    values = vtk_to_numpy(mesh.GetPointData().GetArray(field))
    tri = vtk_to_numpy(mesh.GetPolys().GetData()).reshape(-1, 4)[:, 1:]
    # The slab's lowest z plane: the triangles with all three points on it.
    z = xyz[:, 2]
    tol = 1e-9 * max(1.0, float(np.ptp(xyz[:, :2])))
    onPlane = np.abs(z - z.min()) <= tol + 1e-6 * float(np.ptp(z))
    tri = tri[onPlane[tri].all(axis=1)]
    if len(tri) == 0:
        raise PlotError(f"{path}: no faces in the lowest z plane (is this a 2-D run?)")
    return xyz[:, 0], xyz[:, 1], tri, values


def parse(argv):
    field, rest = "alpha", []
    i = 0
    while i < len(argv):
        if argv[i] == "--field" and i + 1 < len(argv):
            field, i = argv[i + 1], i + 2
        elif argv[i].startswith("--field="):
            field, i = argv[i].split("=", 1)[1], i + 1
        else:
            rest.append(argv[i])
            i += 1
    if len(rest) < 2:
        raise PlotError("usage: alpha_contours.py CASE/output OUT.png [INDEX ...] [--field NAME]")
    output, png = Path(rest[0]), rest[1]
    pvd = output / "case.pvd"
    if not pvd.is_file():
        raise PlotError(f"{pvd}: no such file (give a run's output folder)")
    entries = [(float(d.get("timestep")), output / d.get("file")) for d in ET.parse(pvd).getroot().iter("DataSet")]
    if not entries:
        raise PlotError(f"{pvd}: lists no write times")
    try:
        picks = [int(i) for i in rest[2:]] or list(range(len(entries)))
    except ValueError as e:
        raise PlotError(f"INDEX: expected a whole number, {e}")
    for i in picks:
        if not -len(entries) <= i < len(entries):
            raise PlotError(f"INDEX {i}: {pvd} lists {len(entries)} write times (0 to {len(entries) - 1})")
    return field, png, [entries[i] for i in picks]


def main():
    field, png, picks = parse(sys.argv[1:])
    frames = [(t, read(file, field)) for t, file in picks]

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.tri as mtri

    fig, axes = plt.subplots(1, len(frames), figsize=(3.2 * len(frames), 3.4), squeeze=False)
    for ax, (t, (x, y, tri, a)) in zip(axes[0], frames):
        grid = mtri.Triangulation(x, y, tri)
        if field == "alpha":
            ax.tricontourf(grid, a, levels=[0.05, 0.5, 0.95, 1.01], colors=["#c6dbef", "#6baed6", "#2171b5"])
            if a.min() < 0.5 < a.max():
                ax.tricontour(grid, a, levels=[0.5], colors="k", linewidths=0.8)
        else:
            ax.tricontourf(grid, a, levels=12)
        ax.triplot(grid, color="none")  # sets the limits to the whole mesh
        ax.set_aspect("equal")
        ax.set_title(f"t = {t:.3g} s")
        ax.set_xticks([])
        ax.set_yticks([])
    fig.tight_layout()
    fig.savefig(png, dpi=110)


if __name__ == "__main__":
    try:
        main()
    except PlotError as e:
        print(f"alpha_contours.py: {e}", file=sys.stderr)
        sys.exit(2)
    except ImportError as e:
        print(f"alpha_contours.py: {e} (Debian: python3-vtk9, python3-matplotlib, python3-numpy)", file=sys.stderr)
        sys.exit(2)
