"""Drop-in: the renderer's lights and the property's gradient opacity (issue 9).

Each scene is rendered by vtkHybridVolumeMapper and compared with the reference integrator
(optical model, "Lights" and "Classification": at least 40 dB) and with VTK's GPU ray caster on the
same property, lights, camera and window (reported; asserted to agree loosely, since VTK's
mappers depart from the model: a directional headlight, gradients along index axes, their own
gradient-magnitude scale). A feature that were ignored would fail the "differs from" checks.
"""
import sys

import numpy as np
import vtk  # noqa: F401
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import vtkLight, vtkLightKit
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper

from vtkmodules.util.numpy_support import vtk_to_numpy

from stability_scene import Checks, Scene, psnr, read

checks = Checks()
scene = Scene(size=96)
scene.set_input(read("neghip"))
scene.transfer_function("smooth", name="neghip")
scene.oblique()
scene.renderer.ResetCameraClippingRange()
gpu = vtkOpenGLGPUVolumeRayCastMapper()
gpu.SetInputData(scene.image)
gpu.SetSampleDistance(0.25)
gpu.SetAutoAdjustSampleDistances(0)


def ours():
    scene.volume.SetMapper(scene.mapper)
    return scene.render()


def vtk_gpu():
    scene.volume.SetMapper(gpu)
    image = scene.render()
    scene.volume.SetMapper(scene.mapper)
    return image


last_reference = None


def against_reference(label, minimum=40.0):
    global last_reference
    image = ours()
    reference = scene.reference()
    db, largest, bad = scene.psnr_against(reference)
    checks.check(not scene.errors and db >= minimum,
                 "%s: %.1f dB against the reference (at least %.0f), max %d/255, bad %.1f%%"
                 % (label, db, minimum, largest, 100 * bad))
    w, h = scene.window.GetSize()
    values = vtk_to_numpy(reference.GetPointData().GetScalars()).reshape(h, w, 3)
    last_reference = np.clip(np.rint(values * 255.0), 0, 255).astype(np.uint8)
    return image


def against_vtk(label, image):
    """VTK's GPU mapper departs from the model (a directional headlight, one-sided lights,
    gradients along index axes, its own gradient-magnitude units): this mapper must be as close
    to it as the reference itself is (within 1 dB), i.e. what differs is VTK's departure."""
    theirs = vtk_gpu()
    db = psnr(image, theirs)
    model = psnr(last_reference, theirs)
    checks.check(db >= model - 1.0, "%s: %.1f dB against VTK's GPU mapper, the reference %.1f dB"
                 % (label, db, model))


# The default: the headlight VTK creates. Its image is what the other light set-ups must differ
# from.
headlight = against_reference("default headlight")
against_vtk("default headlight", headlight)

# A light kit (ParaView's default view has one): key, fill, back and head lights.
scene.renderer.RemoveAllLights()
kit = vtkLightKit()
kit.AddLightsToRenderer(scene.renderer)
image = against_reference("vtkLightKit")
checks.check(psnr(image, headlight) < 35.0,
             "vtkLightKit: the image differs from the headlight's (%.1f dB)" % psnr(image, headlight))
against_vtk("vtkLightKit", image)

# Two coloured directional scene lights of different intensities.
scene.renderer.RemoveAllLights()
for position, color, intensity in (((1, 0, 0), (1.0, 0.3, 0.2), 0.8), ((0, 1, 1), (0.2, 0.4, 1.0), 0.6)):
    light = vtkLight()
    light.SetLightTypeToSceneLight()
    light.SetPosition(*position)
    light.SetFocalPoint(0, 0, 0)
    light.SetColor(*color)
    light.SetIntensity(intensity)
    scene.renderer.AddLight(light)
coloured = against_reference("two coloured scene lights")
red, blue = coloured[..., 0].astype(float).sum(), coloured[..., 2].astype(float).sum()
checks.check(abs(red - blue) > 0.05 * (red + blue),
             "two coloured scene lights: the colours show (red %.0f, blue %.0f)" % (red, blue))
against_vtk("two coloured scene lights", coloured)

# A positional spot light with attenuation, close to the volume.
scene.renderer.RemoveAllLights()
centre = scene.image.GetCenter()
spot = vtkLight()
spot.SetLightTypeToSceneLight()
spot.SetPositional(1)
spot.SetPosition(centre[0] + 40, centre[1] + 60, centre[2] + 80)
spot.SetFocalPoint(*centre)
spot.SetConeAngle(20)
spot.SetExponent(2)
spot.SetAttenuationValues(1.0, 0.004, 0.0)
scene.renderer.AddLight(spot)
spotlit = against_reference("positional spot light")
checks.check(psnr(spotlit, headlight) < 35.0,
             "positional spot light: differs from the headlight's (%.1f dB)" % psnr(spotlit, headlight))
spot.SetConeAngle(90)  # no cone: a plain positional light lights more of the volume
wide = ours()
checks.check(wide.astype(float).sum() > spotlit.astype(float).sum(),
             "positional light: without the cone more is lit (%.0f > %.0f)"
             % (wide.astype(float).sum(), spotlit.astype(float).sum()))

# Every light switched off: the ambient term alone.
spot.SwitchOff()
scene.renderer.SetAutomaticLightCreation(0)
dark = against_reference("every light off (ambient only)")
checks.check(dark.astype(float).sum() < 0.5 * headlight.astype(float).sum(),
             "every light off: darker than with the headlight")
scene.renderer.RemoveAllLights()
scene.renderer.SetAutomaticLightCreation(1)
scene.renderer.CreateLight()
checks.check(np.array_equal(ours(), headlight), "the default headlight again: the same image")

# Gradient opacity. The identity (constant 1), as four of the programs set it: the
# same image and the same samples as none at all (it costs nothing).
samples = scene.mapper.GetLastSamples()
identity = vtkPiecewiseFunction()
identity.AddPoint(0, 1.0)
identity.AddPoint(255, 1.0)
scene.property.SetGradientOpacity(identity)
checks.check(np.array_equal(ours(), headlight) and scene.mapper.GetLastSamples() == samples,
             "constant-1 gradient opacity: the same image and samples as none")

# A constant below one scales the opacity: the same image as the scalar opacity scaled.
half = vtkPiecewiseFunction()
half.AddPoint(0, 0.5)
half.AddPoint(100, 0.5)
scene.property.SetGradientOpacity(half)
halved = ours()
scene.property.SetGradientOpacity(identity)
scalar_opacity = scene.property.GetScalarOpacity()
saved = vtkPiecewiseFunction()
saved.DeepCopy(scalar_opacity)
scaled = vtkPiecewiseFunction()
for i in range(saved.GetSize()):
    node = [0.0] * 4
    saved.GetNodeValue(i, node)
    scaled.AddPoint(node[0], 0.5 * node[1])
scene.property.SetScalarOpacity(scaled)
checks.check(np.array_equal(ours(), halved),
             "constant-0.5 gradient opacity: the same image as the scalar opacity halved")
scene.property.SetScalarOpacity(saved)

# A ramp over the gradient magnitude, as medical presets set it: edges stay, flat regions fade.
ramp = vtkPiecewiseFunction()
ramp.AddPoint(10, 0.0)
ramp.AddPoint(60, 1.0)
scene.property.SetGradientOpacity(ramp)
ramped = against_reference("gradient-opacity ramp")
checks.check(psnr(ramped, headlight) < 35.0,
             "gradient-opacity ramp: differs from no gradient opacity (%.1f dB)" % psnr(ramped, headlight))
against_vtk("gradient-opacity ramp", ramped)
scene.property.ShadeOff()
against_reference("gradient-opacity ramp, unshaded")
scene.property.ShadeOn()

# Lossless: every skip off gives the same bits.
ours()
on = scene.float_image()
scene.mapper.UsePassOneBoundsOff()
scene.mapper.UseEmptySpaceLeapingOff()
ours()
checks.check(np.array_equal(on, scene.float_image()),
             "gradient-opacity ramp: every skip off gives the same float image")
scene.mapper.UsePassOneBoundsOn()
scene.mapper.UseEmptySpaceLeapingOn()

# Disabled: as if there were none.
scene.property.DisableGradientOpacityOn()
checks.check(np.array_equal(ours(), headlight), "DisableGradientOpacityOn: the image without it")
scene.property.DisableGradientOpacityOff()
checks.check(not np.array_equal(ours(), headlight), "DisableGradientOpacityOff: the ramp again")

# Independent components, each with its own gradient opacity: the protein and its mirror image,
# a ramp on the second component only.
both = vtk.vtkImageAppendComponents()
flip = vtk.vtkImageFlip()
flip.SetInputData(scene.image)
flip.SetFilteredAxis(0)
both.AddInputData(scene.image)
both.AddInputConnection(flip.GetOutputPort())
both.Update()
two = vtk.vtkImageData()
two.DeepCopy(both.GetOutput())
scene.mapper.SetInputData(two)
gpu.SetInputData(two)
prop = scene.property
prop.IndependentComponentsOn()
prop.DisableGradientOpacityOn()
for c in (0, 1):
    prop.SetScalarOpacity(c, saved)
    prop.SetColor(c, prop.GetRGBTransferFunction(0) if c == 0 else vtk.vtkColorTransferFunction())
second = prop.GetRGBTransferFunction(1)
second.AddRGBPoint(0, 0.2, 0.5, 1.0)
second.AddRGBPoint(255, 0.6, 0.9, 1.0)
prop.ShadeOn(1)
plain = against_reference("two independent components, no gradient opacity")
prop.SetGradientOpacity(1, ramp)
prop.DisableGradientOpacityOff(1)
component_ramp = against_reference("two independent components, a ramp on component 1")
checks.check(psnr(component_ramp, plain) < 40.0,
             "two components: the ramp on component 1 changes the image (%.1f dB)"
             % psnr(component_ramp, plain))
on = scene.float_image()
scene.mapper.UsePassOneBoundsOff()
scene.mapper.UseEmptySpaceLeapingOff()
ours()
checks.check(np.array_equal(on, scene.float_image()),
             "two components with gradient opacity: every skip off gives the same float image")
scene.mapper.UsePassOneBoundsOn()
scene.mapper.UseEmptySpaceLeapingOn()

checks.check(not scene.errors, "no errors (%s)" % scene.errors)
sys.exit(checks.finish())
