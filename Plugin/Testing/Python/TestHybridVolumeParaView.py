"""The ParaView plugin in pvpython (issue 10): LoadPlugin, "Hybrid Volume" on neghip, every
property of the representation reaching vtkHybridVolumeMapper and its vtkVolumeProperty, the
image against its baseline and against the reference integrator on the view's own renderer
(ParaView's light kit, colour map, opacity, ScalarOpacityUnitDistance, Shade), a light-kit change
and another array (ColorBy) that must change the image and still match the reference, and the
statistics read back as information properties, and an array of several components (its magnitude
and one component, as ParaView's "Volume" renders them).

pvpython TestHybridVolumeParaView.py --plugin HybridVolume.so --data DIR --baseline DIR
  [--make-baseline]
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import hybrid_volume_paraview as hv  # noqa: E402
from paraview import simple as pv  # noqa: E402

import hybridvolume  # noqa: E402,F401  (wraps the mapper for Python)
from vtkmodules.vtkRenderingCore import vtkVolumeProperty  # noqa: E402,F401

checks = hv.Checks()
plugin = hv.load_plugin()
data = hv.argument("--data")
baseline_dir = hv.argument("--baseline")

reader = pv.XMLImageDataReader(FileName=[os.path.join(data, "neghip.vti")])
# A second array of the same data set, for ColorBy: 0.8 value + 10, as float.
calc = pv.Calculator(Input=reader)
calc.Function = "0.8 * scalars + 10"
calc.ResultArrayName = "scaled"
calc.ResultArrayType = "Float"
view = hv.make_view()
display = pv.Show(calc, view)
checks.check("Hybrid Volume" in display.Representation.Available,
             "'Hybrid Volume' among the representation types of image data: %s"
             % display.Representation.Available)
display.SetRepresentationType("Hybrid Volume")
pv.ColorBy(display, ("POINTS", "scalars"))
lut, pwf = hv.set_transfer_functions("scalars")
display.Shade = 1
display.Ambient = 0.15
display.Diffuse = 0.8
display.Specular = 0.3
display.SpecularPower = 24.0
display.ScalarOpacityUnitDistance = 1.7

# The actor gets its mapper at the first render (vtkImageVolumeRepresentation).
pv.Render(view)
rep = hv.hybrid_representation(display)
checks.check(rep.GetClassName() == "vtkHybridVolumeRepresentation",
             "the active representation is %s" % rep.GetClassName())
mapper = rep.GetActor().GetMapper()
checks.check(mapper.GetClassName() == "vtkHybridVolumeMapper",
             "the representation's mapper is %s" % mapper.GetClassName())

# The mapper's own settings, each set to a value other than its default, reach the mapper.
settings = [
    ("HybridVolumeSampleDistance", 0.4, "GetSampleDistance", 0.4),
    ("HybridVolumePassOneMode", "Scalar Slices", "GetPassOneMode", 1),
    ("HybridVolumeUsePassOneBounds", 0, "GetUsePassOneBounds", 0),
    ("HybridVolumeEarlyRayTerminationOpacity", 0.97, "GetEarlyRayTerminationOpacity", 0.97),
    ("HybridVolumeRefinementThreshold", 0.125, "GetRefinementThreshold", 0.125),
    ("HybridVolumeInteractiveMode", "Never Preview", "GetInteractiveMode", 2),
    ("HybridVolumeInteractiveUpdateRate", 3.0, "GetInteractiveUpdateRate", 3.0),
    ("HybridVolumeNumberOfThreads", 2, "GetNumberOfThreads", 2),
    ("HybridVolumeBrickSize", 4, "GetBrickSize", 4),
    ("HybridVolumeUseEmptySpaceLeaping", 0, "GetUseEmptySpaceLeaping", 0),
    ("HybridVolumeUseCellLeaping", 1, "GetUseCellLeaping", 1),
    ("HybridVolumeShadingPointsPerStep", 1, "GetShadingPointsPerStep", 1),
    ("HybridVolumeTailOpacity", 0.9, "GetTailOpacity", 0.9),
]
# The properties' defaults are the mapper's own defaults.
fresh = hybridvolume.vtkHybridVolumeMapper()
defaults = {}
for name, value, getter, expected in settings:
    prop_value = display.GetProperty(name)
    domain_text = None
    if isinstance(value, str):
        # An enumeration: its default's text and value.
        available = prop_value.Available
        domain_text = getattr(display, name)
        defaults[name] = str(domain_text).strip("'")
        checks.check(getattr(fresh, getter)() == [0, 1, 2][available.index(defaults[name])],
                     "%s's default (%s) is the mapper's" % (name, defaults[name]))
    else:
        defaults[name] = getattr(display, name)
        checks.check(abs(defaults[name] - getattr(fresh, getter)()) < 1e-12,
                     "%s's default (%s) is the mapper's" % (name, defaults[name]))
for name, value, getter, expected in settings:
    setattr(display, name, value)
    got = getattr(mapper, getter)()
    checks.check(abs(got - expected) < 1e-9, "%s = %s reaches the mapper (%s: %s)"
                 % (name, value, getter, got))
# The properties ParaView shares with its "Volume" representation reach the same objects.
pv.Render(view)
volume = rep.GetActor()
prop = volume.GetProperty()
checks.check(prop.GetShade(0) == 1 and abs(prop.GetAmbient(0) - 0.15) < 1e-9
             and abs(prop.GetDiffuse(0) - 0.8) < 1e-9 and abs(prop.GetSpecular(0) - 0.3) < 1e-9
             and abs(prop.GetSpecularPower(0) - 24.0) < 1e-9,
             "Shade, Ambient, Diffuse, Specular, SpecularPower reach the volume property")
checks.check(abs(prop.GetScalarOpacityUnitDistance(0) - 1.7) < 1e-9,
             "ScalarOpacityUnitDistance reaches the volume property (%g)"
             % prop.GetScalarOpacityUnitDistance(0))
checks.check(prop.GetRGBTransferFunction(0) is lut.GetClientSideObject()
             or prop.GetRGBTransferFunction(0).GetAddressAsString("vtkObject")
             == lut.GetClientSideObject().GetAddressAsString("vtkObject"),
             "the colour map is the property's colour transfer function")
checks.check(prop.GetScalarOpacity(0).GetAddressAsString("vtkObject")
             == pwf.GetClientSideObject().GetAddressAsString("vtkObject"),
             "the opacity map is the property's scalar opacity")
ctf_range = prop.GetRGBTransferFunction(0).GetRange()
checks.check(abs(ctf_range[0]) < 1e-9 and abs(ctf_range[1] - 255.0) < 1e-9,
             "the colour map's scalar range reaches the property: %s" % (ctf_range,))
checks.check(mapper.GetArrayName() == "scalars" and mapper.GetScalarMode() == 3,
             "the selected array reaches the mapper (%s, scalar mode %d)"
             % (mapper.GetArrayName(), mapper.GetScalarMode()))
display.BlendMode = "Isosurface"
checks.check(mapper.GetBlendMode() == mapper.ISOSURFACE_BLEND,
             "BlendMode 'Isosurface' reaches the mapper (%d)" % mapper.GetBlendMode())
display.BlendMode = "Composite"
checks.check(mapper.GetBlendMode() == 0, "BlendMode 'Composite' reaches the mapper")
display.UseCropping = 1
display.CroppingOrigin = [10.0, 0.0, 0.0]
display.CroppingScale = [0.5, 1.0, 1.0]
pv.Render(view)
planes = mapper.GetCroppingRegionPlanes()
checks.check(mapper.GetCropping() == 1 and abs(planes[0] - 10.0) < 1e-9
             and abs(planes[1] - (10.0 + 0.5 * 63.0)) < 1e-9,
             "UseCropping, CroppingOrigin, CroppingScale reach the mapper (planes %s)" % (planes,))
display.UseCropping = 0
checks.check(mapper.GetCropping() == 0, "Cropping off reaches the mapper")
# Back to the defaults for the images (all cores, brick faces, skipping on).
for name in defaults:
    setattr(display, name, defaults[name])
checks.check(mapper.GetPassOneMode() == 0 and mapper.GetBrickSize() == 8
             and mapper.GetNumberOfThreads() == 0, "the settings are back to their defaults (%s)"
             % defaults)
display.HybridVolumeSampleDistance = 0.5
display.HybridVolumeInteractiveMode = "Never Preview"  # still frames only: every render casts rays

# ParaView's default lights: its light kit (key, fill, back, head) on the view's renderer.
lights = view.GetRenderer().GetLights()
checks.check(lights.GetNumberOfItems() >= 4, "the view's renderer holds %d lights (light kit)"
             % lights.GetNumberOfItems())

image = hv.window_pixels(view)
display.UpdatePropertyInformation()
rays = display.GetPropertyValue("HybridVolumeLastRaysCast")
total = display.GetPropertyValue("HybridVolumeLastTotalTime")
samples = display.GetPropertyValue("HybridVolumeLastSamples")
distance = display.GetPropertyValue("HybridVolumeLastSampleDistance")
checks.check(rays == mapper.GetLastRaysCast() or mapper.GetLastFrameReused(),
             "statistics as information properties: %d rays, %d samples, %.4f s, sample "
             "distance %.3g" % (rays, samples, total, distance))
checks.check(rays > 1000 and samples > rays and total > 0.0 and abs(distance - 0.5) < 1e-9,
             "the frame cast rays (%d rays, %d samples)" % (rays, samples))
checks.check(image.max() > 40, "the volume is drawn (brightest pixel %d)" % image.max())

baseline = os.path.join(baseline_dir, "TestHybridVolumeParaView.png")
if "--make-baseline" in sys.argv:
    hv.write_png(image, baseline)
    print("wrote %s" % baseline)
expected = hv.read_png(baseline)
db, largest = hv.psnr(image, expected) if expected is not None else (0.0, 255)
checks.check(db >= 45.0, "%.1f dB (max %d/255) against the baseline (at least 45)" % (db, largest))

reference = hv.reference_pixels(view, display)
db, largest = hv.psnr(image, reference)
checks.check(db >= 40.0, "light kit, shaded: %.1f dB (max %d/255) against the reference "
             "(at least 40)" % (db, largest))

# A warmer key light changes the colours; the image follows and still matches the reference.
view.KeyLightWarmth = 0.95
view.KeyLightIntensity = 1.0
warm = hv.window_pixels(view)
db_change, _ = hv.psnr(warm, image)
checks.check(db_change < 40.0, "a warmer, brighter key light changes the image (%.1f dB from "
             "the default)" % db_change)
db, largest = hv.psnr(warm, hv.reference_pixels(view, display))
checks.check(db >= 40.0, "warm key light: %.1f dB (max %d/255) against the reference" %
             (db, largest))

# Shade off: the mapper follows (unshaded image against the reference).
display.Shade = 0
flat = hv.window_pixels(view)
checks.check(hv.psnr(flat, warm)[0] < 40.0, "Shade off changes the image")
db, largest = hv.psnr(flat, hv.reference_pixels(view, display))
checks.check(db >= 40.0, "unshaded: %.1f dB (max %d/255) against the reference" % (db, largest))
display.Shade = 1

# Another array (ColorBy): the mapper samples it, with its own colour and opacity maps.
pv.ColorBy(display, ("POINTS", "scaled"))
hv.set_transfer_functions("scaled")
pv.Render(view)
checks.check(mapper.GetArrayName() == "scaled", "ColorBy 'scaled' reaches the mapper (%s)"
             % mapper.GetArrayName())
scaled = hv.window_pixels(view)
checks.check(hv.psnr(scaled, warm)[0] < 40.0, "the other array gives another image (%.1f dB "
             "from the first)" % hv.psnr(scaled, warm)[0])
ref_inv = hv.reference_pixels(view, display)
db, largest = hv.psnr(scaled, ref_inv)
checks.check(db >= 40.0, "array 'scaled': %.1f dB (max %d/255) against the reference"
             % (db, largest))

# The same in pass-1 mode "Scalar Slices", whose scalar texture is re-made for the other array
# (8-bit before, float now), and back to the first array.
# The slices can miss thin material (lossy by design): the second array must be as close to its
# reference as the first is to its own (a texture left in the first array's format gives an
# empty image, below 10 dB).
display.HybridVolumePassOneMode = "Scalar Slices"
pv.ColorBy(display, ("POINTS", "scalars"))
first_db = hv.psnr(hv.window_pixels(view), hv.reference_pixels(view, display))[0]
pv.ColorBy(display, ("POINTS", "scaled"))
slices = hv.window_pixels(view)
db, largest = hv.psnr(slices, hv.reference_pixels(view, display))
checks.check(db >= first_db - 3.0, "scalar slices: array 'scaled' after 'scalars' %.1f dB (max "
             "%d/255) against its reference, 'scalars' %.1f dB" % (db, largest, first_db))
display.HybridVolumePassOneMode = "Brick Faces"

# Cropping as ParaView sets it (UseCropping, CroppingOrigin, CroppingScale: the middle region, a
# slab of half the data along x): the image changes and matches the reference.
display.UseCropping = 1
display.CroppingOrigin = [10.0, 0.0, 0.0]
display.CroppingScale = [0.5, 1.0, 1.0]
cropped = hv.window_pixels(view)
checks.check(hv.psnr(cropped, scaled)[0] < 40.0, "cropping changes the image (%.1f dB from the "
             "uncropped)" % hv.psnr(cropped, scaled)[0])
db, largest = hv.psnr(cropped, hv.reference_pixels(view, display))
checks.check(db >= 40.0, "cropped: %.1f dB (max %d/255) against the reference" % (db, largest))
display.UseCropping = 0

# ScalarOpacityUnitDistance changes the image.
display.ScalarOpacityUnitDistance = 6.0
thick = hv.window_pixels(view)
checks.check(hv.psnr(thick, scaled)[0] < 40.0, "ScalarOpacityUnitDistance 6 changes the image")
db, largest = hv.psnr(thick, hv.reference_pixels(view, display))
checks.check(db >= 40.0, "unit distance 6: %.1f dB (max %d/255) against the reference"
             % (db, largest))

# An array of several components: ParaView colours by its magnitude by default (the colour map's
# vector mode), which "Volume" hands to vtkSmartVolumeMapper (VectorMode); the representation
# hands it to this mapper. Its magnitude and one of its components ("X", with the property's
# functions) each match the reference and ParaView's own "Volume" (unit distance 1: "Volume"
# applies the display's unit distance to component 0 only).
display.ScalarOpacityUnitDistance = 1.0
pv.Hide(calc, view)
vectors = pv.Calculator(Input=reader)
vectors.Function = "iHat*scalars + jHat*0.5*scalars + kHat*20"
vectors.ResultArrayName = "vec"
vectors.ResultArrayType = "Float"
vec_display = pv.Show(vectors, view)
vec_display.SetRepresentationType("Hybrid Volume")
vec_display.HybridVolumeInteractiveMode = "Never Preview"
vec_display.ScalarOpacityUnitDistance = 1.0
vector_images = {}
for mode, label in (("Magnitude", "magnitude"), ("X", "component X")):
    vec_display.SetRepresentationType("Hybrid Volume")
    pv.ColorBy(vec_display, ("POINTS", "vec", mode))
    vec_lut, _ = hv.set_transfer_functions("vec")
    ours = hv.window_pixels(view)
    vector_images[mode] = ours
    vec_mapper = hv.hybrid_representation(vec_display).GetActor().GetMapper()
    expected_mode = (0, 0) if mode == "Magnitude" else (1, 0)
    checks.check((vec_mapper.GetVectorMode(), vec_mapper.GetVectorComponent()) == expected_mode,
                 "ColorBy 'vec' %s: the mapper's VectorMode %d, VectorComponent %d"
                 % (mode, vec_mapper.GetVectorMode(), vec_mapper.GetVectorComponent()))
    db, largest = hv.psnr(ours, hv.reference_pixels(view, vec_display))
    checks.check(db >= 40.0, "vectors, %s: %.1f dB (max %d/255) against the reference"
                 % (label, db, largest))
    vec_display.SetRepresentationType("Volume")
    theirs = hv.window_pixels(view)
    db, largest = hv.psnr(ours, theirs)
    checks.check(db >= 45.0, "vectors, %s: ParaView's \"Volume\" %.1f dB (max %d/255) from ours"
                 % (label, db, largest))
checks.check(hv.psnr(vector_images["Magnitude"], vector_images["X"])[0] < 35.0,
             "the vector mode matters: component X is %.1f dB from the magnitude"
             % hv.psnr(vector_images["Magnitude"], vector_images["X"])[0])
pv.Delete(vec_display)
del vec_mapper

# Representation and view deleted before the interpreter exits: the session's own teardown can
# destroy the window before the representation that holds this script's references.
del mapper, rep, volume, prop
pv.Delete(display)
pv.Delete(view)
sys.exit(checks.finish())
