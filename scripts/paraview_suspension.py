"""ParaView (pvpython) picture of a run directory's last VTK snapshot: the membranes of
cells_NNNNNN.vtp coloured by T_iso/Gs, and the fluid's u_z/U_wall on the slice x = Lx/2 of
fields_NNNNNN.vti, seen along x (the shear plane z-y). docs/run-directory.md, "VTK snapshots".

    pvpython scripts/paraview_suspension.py RUN_DIR [OUT.png]     (default RUN_DIR/paraview.png)

Not run where it was written (no ParaView there). For the whole run in the GUI: File > Open
RUN_DIR/fields.pvd, Apply, and play.
"""
import glob
import os
import sys

from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction, Render, ResetCamera, SaveScreenshot,
                             Show, Slice, XMLImageDataReader, XMLPolyDataReader)


def main(run_dir, out):
    vti = sorted(glob.glob(os.path.join(run_dir, "fields_*.vti")))
    vtp = sorted(glob.glob(os.path.join(run_dir, "cells_*.vtp")))
    if not vti:
        print("paraview_suspension: no fields_*.vti in " + run_dir + " (output.vtk = true?)")
        return 1
    view = CreateView("RenderView")
    view.ViewSize = [1600, 900]
    view.OrientationAxesVisibility = 1

    fluid = XMLImageDataReader(FileName=[vti[-1]])
    fluid.UpdatePipeline()
    (x0, x1, y0, y1, z0, z1) = fluid.GetDataInformation().GetBounds()
    cut = Slice(Input=fluid)
    cut.SliceType = "Plane"
    cut.SliceType.Origin = [0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * (z0 + z1)]
    cut.SliceType.Normal = [1.0, 0.0, 0.0]
    shown = Show(cut, view)
    ColorBy(shown, ("POINTS", "u_over_Uwall", "Z"))
    shown.RescaleTransferFunctionToDataRange(True, False)
    shown.SetScalarBarVisibility(view, True)
    GetColorTransferFunction("u_over_Uwall").ApplyPreset("Viridis (matplotlib)", True)

    if vtp:  # the membranes, in front of the slice for a camera on +x
        cells = XMLPolyDataReader(FileName=[vtp[-1]])
        membranes = Show(cells, view)
        ColorBy(membranes, ("CELLS", "T_iso"))
        membranes.RescaleTransferFunctionToDataRange(True, False)
        membranes.SetScalarBarVisibility(view, True)
        GetColorTransferFunction("T_iso").ApplyPreset("Cool to Warm", True)

    view.CameraPosition = [x1 + 10.0 * (x1 - x0), 0.5 * (y0 + y1), 0.5 * (z0 + z1)]
    view.CameraFocalPoint = [0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * (z0 + z1)]
    view.CameraViewUp = [0.0, 1.0, 0.0]  # y, the gradient, up; z, the flow, across
    view.CameraParallelProjection = 1
    ResetCamera(view)
    Render(view)
    SaveScreenshot(out, view, ImageResolution=[1600, 900])
    print("paraview_suspension: wrote " + out)
    return 0


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        print(__doc__)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2] if len(sys.argv) == 3 else os.path.join(sys.argv[1], "paraview.png")))
