"""pvbatch script: neghip shown as "Hybrid Volume" in a render view of all ranks (each rank holds
its piece; IceT composites them in visibility order); rank 0 writes the image.

mpiexec -n N pvbatch HybridVolumeParallelRender.py --plugin HybridVolume.so --data DIR
  --output image.png [--representation "Hybrid Volume"] [--size 96]
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hybrid_volume_paraview as hv  # noqa: E402
from paraview import simple as pv  # noqa: E402
from paraview import servermanager  # noqa: E402

hv.SIZE = int(hv.argument("--size", "96"))
representation = hv.argument("--representation", "Hybrid Volume")
pv.LoadPlugin(hv.argument("--plugin"), remote=False, ns=globals())
reader = pv.XMLImageDataReader(FileName=[os.path.join(hv.argument("--data"), "neghip.vti")])
if hv.argument("--voi"):
    # A small part of the data (more processes than it has cells to share: some get nothing).
    reader = pv.ExtractSubset(Input=reader, VOI=[int(v) for v in hv.argument("--voi").split(",")])
association = "POINTS"
if "--cells" in sys.argv:
    # Cell scalars (samples at the cell centres).
    reader = pv.PointDatatoCellData(Input=reader)
    association = "CELLS"
view = hv.make_view()
display = pv.Show(reader, view)
display.SetRepresentationType(representation)
pv.ColorBy(display, (association, "scalars"))
hv.set_transfer_functions("scalars")
display.Shade = int(hv.argument("--shade", "1"))
display.ScalarOpacityUnitDistance = 1.7
if representation == "Hybrid Volume":
    display.HybridVolumeInteractiveMode = "Never Preview"
    if "--no-skip" in sys.argv:
        display.HybridVolumeUsePassOneBounds = 0
        display.HybridVolumeUseEmptySpaceLeaping = 0
if "--sphere" in sys.argv:
    # Opaque geometry through the volume (each rank holds a piece of it too): it must cut the
    # volume as in one process.
    bounds = reader.GetDataInformation().GetBounds()
    centre = [0.5 * (bounds[2 * a] + bounds[2 * a + 1]) for a in range(3)]
    sphere = pv.Sphere(Center=centre, Radius=0.3 * (bounds[1] - bounds[0]),
                       ThetaResolution=32, PhiResolution=32)
    surface = pv.Show(sphere, view)
    surface.DiffuseColor = [0.3, 0.8, 0.4]
    surface.ColorArrayName = [None, ""]
pv.Render(view)
pieces = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
info = reader.GetDataInformation()
print("ranks %d, %d points in all" % (pieces, info.GetNumberOfPoints()))
pv.SaveScreenshot(hv.argument("--output"), view, ImageResolution=[hv.SIZE, hv.SIZE])
pv.Delete(display)
pv.Delete(view)
