"""A CT head with a medical preset: skin and bone, gradient opacity, shading.

A VTK volume program as users write them; the mapper is chosen on the one import line below.
"""
import os

from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkIOXML import vtkXMLImageDataReader
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderer, vtkRenderWindow,
                                         vtkRenderWindowInteractor, vtkVolume, vtkVolumeProperty)
import vtkmodules.vtkInteractionStyle  # noqa: F401
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
from hybridvolume import vtkHybridVolumeMapper as VolumeMapper

DATA = os.environ.get("HYBRIDVOLUME_DATA", os.path.join(os.path.dirname(__file__), "../../../../shared/data"))

reader = vtkXMLImageDataReader()
reader.SetFileName(os.path.join(DATA, "cthead8.vti"))

mapper = VolumeMapper()
mapper.SetInputConnection(reader.GetOutputPort())
mapper.SetBlendModeToComposite()

color = vtkColorTransferFunction()
color.AddRGBPoint(0, 0.0, 0.0, 0.0)
color.AddRGBPoint(60, 0.55, 0.25, 0.15)
color.AddRGBPoint(90, 0.88, 0.60, 0.50)
color.AddRGBPoint(130, 1.0, 0.94, 0.85)
color.AddRGBPoint(255, 1.0, 1.0, 0.95)

opacity = vtkPiecewiseFunction()
opacity.AddPoint(0, 0.0)
opacity.AddPoint(60, 0.0)
opacity.AddPoint(80, 0.05)
opacity.AddPoint(110, 0.05)
opacity.AddPoint(140, 0.6)
opacity.AddPoint(255, 0.8)

gradient_opacity = vtkPiecewiseFunction()
gradient_opacity.AddPoint(0, 0.0)
gradient_opacity.AddPoint(8, 0.3)
gradient_opacity.AddPoint(30, 1.0)

prop = vtkVolumeProperty()
prop.SetColor(color)
prop.SetScalarOpacity(opacity)
prop.SetGradientOpacity(gradient_opacity)
prop.SetInterpolationTypeToLinear()
prop.ShadeOn()
prop.SetAmbient(0.2)
prop.SetDiffuse(0.9)
prop.SetSpecular(0.3)
prop.SetSpecularPower(15)
prop.SetScalarOpacityUnitDistance(2.0)

volume = vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)

ren = vtkRenderer()
ren.AddViewProp(volume)
ren.SetBackground(0.1, 0.1, 0.15)
renWin = vtkRenderWindow()
renWin.SetSize(160, 160)
renWin.SetMultiSamples(0)
renWin.AddRenderer(ren)
iren = vtkRenderWindowInteractor()
iren.SetRenderWindow(renWin)

camera = ren.GetActiveCamera()
camera.SetViewUp(0, 0, -1)
camera.SetPosition(0, -1, 0)
camera.SetFocalPoint(0, 0, 0)
ren.ResetCamera()
camera.Azimuth(30)
camera.Elevation(20)
camera.Dolly(1.3)
ren.ResetCameraClippingRange()
renWin.Render()

if __name__ == "__main__":
    iren.Start()
