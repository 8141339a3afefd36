"""An MR head coloured through a lookup table into an RGBA volume (dependent components: the
colour is the data's, the opacity comes from the fourth component), shaded.

A VTK volume program as users write them; the mapper is chosen on the one import line below.
"""
import os

from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkImagingCore import vtkImageMapToColors
from vtkmodules.vtkIOXML import vtkXMLImageDataReader
from vtkmodules.vtkRenderingCore import (vtkRenderer, vtkRenderWindow, vtkRenderWindowInteractor,
                                         vtkVolume, vtkVolumeProperty)
import vtkmodules.vtkInteractionStyle  # noqa: F401
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
from hybridvolume import vtkHybridVolumeMapper as VolumeMapper

DATA = os.environ.get("HYBRIDVOLUME_DATA", os.path.join(os.path.dirname(__file__), "../../../../shared/data"))

reader = vtkXMLImageDataReader()
reader.SetFileName(os.path.join(DATA, "mrhead.vti"))

table = vtkLookupTable()
table.SetTableRange(0, 255)
table.SetHueRange(0.08, 0.0)
table.SetSaturationRange(0.5, 0.2)
table.SetValueRange(0.4, 1.0)
table.SetAlphaRange(0.0, 1.0)
table.Build()
colors = vtkImageMapToColors()
colors.SetInputConnection(reader.GetOutputPort())
colors.SetLookupTable(table)
colors.SetOutputFormatToRGBA()

mapper = VolumeMapper()
mapper.SetInputConnection(colors.GetOutputPort())

opacity = vtkPiecewiseFunction()
opacity.AddPoint(0, 0.0)
opacity.AddPoint(40, 0.0)
opacity.AddPoint(120, 0.3)
opacity.AddPoint(255, 0.9)
prop = vtkVolumeProperty()
prop.IndependentComponentsOff()
prop.SetScalarOpacity(opacity)
prop.SetInterpolationTypeToLinear()
prop.ShadeOn()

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
camera.SetViewUp(0, 0, 1)
camera.SetPosition(0, -1, 0)
camera.SetFocalPoint(0, 0, 0)
ren.ResetCamera()
camera.Azimuth(-35)
ren.ResetCameraClippingRange()
renWin.Render()

if __name__ == "__main__":
    iren.Start()
