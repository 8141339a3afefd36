"""A CT skull (16-bit, Hounsfield units) cropped to a sub-volume, cut by a clipping plane, with a
cone placed by vtkVolumePicker where the picked ray meets the bone.

A VTK volume program as users write them; the mapper is chosen on the one import line below.
"""
import os

from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction, vtkPlane
from vtkmodules.vtkFiltersSources import vtkConeSource
from vtkmodules.vtkIOXML import vtkXMLImageDataReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkColorTransferFunction, vtkPolyDataMapper,
                                         vtkRenderer, vtkRenderWindow, vtkRenderWindowInteractor,
                                         vtkVolume, vtkVolumeProperty)
from vtkmodules.vtkRenderingVolume import vtkVolumePicker
import vtkmodules.vtkInteractionStyle  # noqa: F401
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
from hybridvolume import vtkHybridVolumeMapper as VolumeMapper

DATA = os.environ.get("HYBRIDVOLUME_DATA", os.path.join(os.path.dirname(__file__), "../../../../shared/data"))

reader = vtkXMLImageDataReader()
reader.SetFileName(os.path.join(DATA, "cranium.vti"))
reader.Update()
bounds = reader.GetOutput().GetBounds()
centre = reader.GetOutput().GetCenter()

mapper = VolumeMapper()
mapper.SetInputConnection(reader.GetOutputPort())
mapper.CroppingOn()
mapper.SetCroppingRegionPlanes(bounds[0], centre[0] + 40, bounds[2], bounds[3],
                               bounds[4] + 30, bounds[5])
mapper.SetCroppingRegionFlagsToSubVolume()
plane = vtkPlane()
plane.SetOrigin(centre[0], centre[1] + 20, centre[2])
plane.SetNormal(0, -1, 0.3)
mapper.AddClippingPlane(plane)

color = vtkColorTransferFunction()
color.AddRGBPoint(-1024, 0.0, 0.0, 0.0)
color.AddRGBPoint(-200, 0.6, 0.3, 0.2)
color.AddRGBPoint(300, 0.95, 0.85, 0.7)
color.AddRGBPoint(1500, 1.0, 1.0, 0.95)
opacity = vtkPiecewiseFunction()
opacity.AddPoint(-1024, 0.0)
opacity.AddPoint(150, 0.0)
opacity.AddPoint(400, 0.7)
opacity.AddPoint(2986, 0.9)
prop = vtkVolumeProperty()
prop.SetColor(color)
prop.SetScalarOpacity(opacity)
prop.SetInterpolationTypeToLinear()
prop.ShadeOn()
prop.SetAmbient(0.3)
prop.SetDiffuse(0.7)
prop.SetSpecular(0.2)

volume = vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)

ren = vtkRenderer()
ren.AddViewProp(volume)
ren.SetBackground(0.1, 0.12, 0.15)
renWin = vtkRenderWindow()
renWin.SetSize(160, 160)
renWin.SetMultiSamples(0)
renWin.AddRenderer(ren)
iren = vtkRenderWindowInteractor()
iren.SetRenderWindow(renWin)
camera = ren.GetActiveCamera()
camera.SetFocalPoint(*centre)
camera.SetPosition(centre[0] - 400, centre[1] - 250, centre[2] + 150)
camera.SetViewUp(0, 0, 1)
ren.ResetCamera()
camera.Dolly(1.4)
ren.ResetCameraClippingRange()
renWin.Render()

# Pick the bone under the window's centre and point a cone at it.
picker = vtkVolumePicker()
picker.SetTolerance(1e-6)
picker.SetVolumeOpacityIsovalue(0.5)
picker.Pick(80, 80, 0, ren)
cone = vtkConeSource()
cone.SetHeight(40)
cone.SetRadius(12)
cone.SetResolution(24)
cone_mapper = vtkPolyDataMapper()
cone_mapper.SetInputConnection(cone.GetOutputPort())
cone_actor = vtkActor()
cone_actor.SetMapper(cone_mapper)
cone_actor.GetProperty().SetColor(0.2, 0.8, 0.3)
cone_actor.SetPosition(*picker.GetPickPosition())
normal = picker.GetPickNormal()
cone_actor.SetOrientation(0, 0, 0)
cone_actor.RotateWXYZ(180, (normal[0] + 1.0) * 0.5, normal[1] * 0.5, normal[2] * 0.5)
ren.AddActor(cone_actor)
renWin.Render()

if __name__ == "__main__":
    iren.Start()
