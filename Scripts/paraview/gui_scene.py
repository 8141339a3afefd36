"""The scene of Documentation/images/paraview_hybrid_volume.png, run by the ParaView GUI
(paraview --script=gui_scene.py; see paraview_gui_screenshot.sh)."""
import os
from paraview.simple import *
LoadPlugin(os.environ["HYBRIDVOLUME_PLUGIN"], remote=False, ns=globals())
r = XMLImageDataReader(registrationName="neghip.vti", FileName=[os.environ["HYBRIDVOLUME_DATA"] + "/neghip.vti"])
v = GetActiveViewOrCreate("RenderView")
d = Show(r, v)
d.SetRepresentationType("Hybrid Volume")
ColorBy(d, ("POINTS", "scalars"))
lut = GetColorTransferFunction("scalars")
lut.ApplyPreset("Cool to Warm", True)
pwf = GetOpacityTransferFunction("scalars")
pwf.Points = [0.0, 0.0, 0.5, 0.0, 40.0, 0.0, 0.5, 0.0, 120.0, 0.35, 0.5, 0.0, 255.0, 0.9, 0.5, 0.0]
d.Shade = 1
v.OrientationAxesVisibility = 1
v.CameraFocalPoint = [31.5, 31.5, 31.5]
v.CameraPosition = [151.5, -38.5, 121.5]
v.CameraViewUp = [0.0, 0.0, 1.0]
SetActiveSource(r)
Render(v)
