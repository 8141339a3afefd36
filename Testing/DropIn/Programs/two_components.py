"""A CT head with a second, independent component: a mask of the bone, smoothed, as a
segmentation would give it. Each component has its own colour, opacity, shading and weight.

A VTK volume program as users write them; the mapper is chosen on the one import line below.
"""
import os

from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkImagingCore import vtkImageAppendComponents, vtkImageThreshold
from vtkmodules.vtkImagingGeneral import vtkImageGaussianSmooth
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
bone = vtkImageThreshold()
bone.SetInputConnection(reader.GetOutputPort())
bone.ThresholdByUpper(120)
bone.SetInValue(255)
bone.SetOutValue(0)
smooth = vtkImageGaussianSmooth()
smooth.SetInputConnection(bone.GetOutputPort())
smooth.SetStandardDeviations(1.5, 1.5, 1.0)
both = vtkImageAppendComponents()
both.AddInputConnection(reader.GetOutputPort())
both.AddInputConnection(smooth.GetOutputPort())

mapper = VolumeMapper()
mapper.SetInputConnection(both.GetOutputPort())

skin_color = vtkColorTransferFunction()
skin_color.AddRGBPoint(0, 0.0, 0.0, 0.0)
skin_color.AddRGBPoint(70, 0.9, 0.6, 0.45)
skin_color.AddRGBPoint(255, 1.0, 0.9, 0.8)
skin_opacity = vtkPiecewiseFunction()
skin_opacity.AddPoint(0, 0.0)
skin_opacity.AddPoint(50, 0.0)
skin_opacity.AddPoint(80, 0.04)
skin_opacity.AddPoint(255, 0.04)
mask_color = vtkColorTransferFunction()
mask_color.AddRGBPoint(0, 0.2, 0.4, 1.0)
mask_color.AddRGBPoint(255, 0.3, 0.9, 1.0)
mask_opacity = vtkPiecewiseFunction()
mask_opacity.AddPoint(0, 0.0)
mask_opacity.AddPoint(100, 0.0)
mask_opacity.AddPoint(180, 0.5)
mask_opacity.AddPoint(255, 0.8)

prop = vtkVolumeProperty()
prop.IndependentComponentsOn()
prop.SetColor(0, skin_color)
prop.SetScalarOpacity(0, skin_opacity)
prop.SetColor(1, mask_color)
prop.SetScalarOpacity(1, mask_opacity)
prop.SetComponentWeight(0, 1.0)
prop.SetComponentWeight(1, 0.7)
prop.SetInterpolationTypeToLinear()
prop.ShadeOn(0)
prop.ShadeOn(1)
prop.SetDiffuse(1, 0.9)
prop.SetSpecular(1, 0.4)

volume = vtkVolume()
volume.SetMapper(mapper)
volume.SetProperty(prop)
ren = vtkRenderer()
ren.AddViewProp(volume)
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
camera.Azimuth(-50)
camera.Elevation(15)
ren.ResetCameraClippingRange()
renWin.Render()

if __name__ == "__main__":
    iren.Start()
