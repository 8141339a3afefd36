"""Two volumes in one renderer, each with its own property, and an outline around each.

A VTK volume program as users write them; the mapper is chosen on the one import line below.
"""
import os

from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkFiltersModeling import vtkOutlineFilter
from vtkmodules.vtkIOXML import vtkXMLImageDataReader
from vtkmodules.vtkRenderingCore import (vtkActor, vtkColorTransferFunction, vtkPolyDataMapper,
                                         vtkRenderer, vtkRenderWindow, vtkRenderWindowInteractor,
                                         vtkVolume, vtkVolumeProperty)
import vtkmodules.vtkInteractionStyle  # noqa: F401
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
from hybridvolume import vtkHybridVolumeMapper as VolumeMapper

DATA = os.environ.get("HYBRIDVOLUME_DATA", os.path.join(os.path.dirname(__file__), "../../../../shared/data"))

ren = vtkRenderer()
ren.SetBackground(0.15, 0.15, 0.2)


def add_volume(name, position, rgb, peak):
    reader = vtkXMLImageDataReader()
    reader.SetFileName(os.path.join(DATA, name + ".vti"))
    mapper = VolumeMapper()
    mapper.SetInputConnection(reader.GetOutputPort())
    color = vtkColorTransferFunction()
    color.AddRGBPoint(0, 0.0, 0.0, 0.0)
    color.AddRGBPoint(80, *rgb)
    color.AddRGBPoint(255, 1.0, 1.0, 1.0)
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(0, 0.0)
    opacity.AddPoint(40, 0.0)
    opacity.AddPoint(120, peak)
    opacity.AddPoint(255, peak)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOn()
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    volume.SetPosition(*position)
    ren.AddVolume(volume)
    outline = vtkOutlineFilter()
    outline.SetInputConnection(reader.GetOutputPort())
    outline_mapper = vtkPolyDataMapper()
    outline_mapper.SetInputConnection(outline.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(outline_mapper)
    actor.SetPosition(*position)
    actor.GetProperty().SetColor(*rgb)
    ren.AddActor(actor)
    return volume


protein = add_volume("neghip", (0, 0, 0), (0.9, 0.5, 0.3), 0.4)
fullerene = add_volume("bucky", (80, 10, 0), (0.3, 0.6, 0.9), 0.6)
fullerene.SetScale(1.5)

renWin = vtkRenderWindow()
renWin.SetSize(200, 120)
renWin.SetMultiSamples(0)
renWin.AddRenderer(ren)
iren = vtkRenderWindowInteractor()
iren.SetRenderWindow(renWin)
ren.ResetCamera()
ren.GetActiveCamera().Elevation(25)
ren.GetActiveCamera().Azimuth(15)
ren.GetActiveCamera().Dolly(1.4)
ren.ResetCameraClippingRange()
renWin.Render()

if __name__ == "__main__":
    iren.Start()
