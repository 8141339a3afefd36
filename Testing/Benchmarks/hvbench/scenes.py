"""Data sets, transfer functions, views, and the JSON scene description of one case.

A *scene description* (a plain dict, written as JSON) fully describes one case: the data file and
how to read it (and what it must contain), the scalar range, the colour and opacity transfer
functions as nodes, the shading, the blend mode, the camera (position, focal point, view up, view
angle, parallel scale, projection, clipping range), the window (size, background) and the sample
distances. Any process with VTK (Debian's 9.2 here, or the pip wheel's 9.7 in the peer process)
builds the same volume, property and camera from it with the functions below, which use only VTK
API that both have. The benchmark process makes the descriptions with the project's presets
(vtkHybridVolumePresets), then builds every renderer's property from the description, its own
included, so that all renderers see exactly the same nodes.

Pure Python: VTK comes in as an argument (the `vtk` module of the calling process).
"""
import json
import math
import os

from . import BenchmarkError

SCENE_FORMAT = 1

ALL_DATA_SETS = ["aneurism", "engine", "cthead8", "cranium", "stent", "bunny"]
# Data sets made from another one, the same way in every process: (base data set, derivation).
# "engine-2c": two independent components, the engine and the engine mirrored along x, with the
# same transfer functions on both (the benchmark's two-component case, issue 9).
DERIVED_DATA_SETS = {"engine-2c": ("engine", "second component mirrored along x")}
DATA_SET_CHOICES = ALL_DATA_SETS + list(DERIVED_DATA_SETS)
ALL_VIEWS = ["axis", "oblique", "closeup"]
ALL_TRANSFER_FUNCTIONS = ["steep", "smooth"]
# "iso": iso-surface blending at the data set's threshold + 1% of its range (the paper's Figure 7,
# left column). No reference image exists for it (the optical model defines composite images), and
# vtkFixedPointVolumeRayCastMapper has no iso-surface mode: times only, our mapper and the GPU's.
# The features of a drop-in mapper (issue 9), each with the smooth preset's functions:
# "mip": maximum-intensity blending; "crop": composite, cropped to the sub-volume x < centre
# (CroppingRegionFlags SubVolume, planes in data coordinates).
FEATURE_TRANSFER_FUNCTIONS = ["mip", "crop"]
TRANSFER_FUNCTION_CHOICES = ALL_TRANSFER_FUNCTIONS + ["iso"] + FEATURE_TRANSFER_FUNCTIONS
BLEND_MODES = {"iso": "iso-surface", "mip": "maximum-intensity"}
# vtkVolumeMapper's SubVolume flags: the centre region of the 27 only.
SUB_VOLUME_FLAGS = 0x0002000
# The large data set is rendered from one view only, so that the full run fits in about an hour.
DATASET_VIEWS = {"bunny": ["oblique"]}

# The camera as the scene description holds it: (key, getter, setter). Applied in this order.
CAMERA_FIELDS = [
    ("position", "GetPosition", "SetPosition"),
    ("focal_point", "GetFocalPoint", "SetFocalPoint"),
    ("view_up", "GetViewUp", "SetViewUp"),
    ("view_angle", "GetViewAngle", "SetViewAngle"),
    ("parallel_scale", "GetParallelScale", "SetParallelScale"),
    ("parallel_projection", "GetParallelProjection", "SetParallelProjection"),
    ("clipping_range", "GetClippingRange", "SetClippingRange"),
]


def views_for(dataset, views):
    return [view for view in views if view in DATASET_VIEWS.get(dataset, views)]


def case_id_of(dataset, transfer_function, view):
    return "%s/%s/%s" % (dataset, transfer_function, view)


# ------------------------------------------------------------------------------------------------
# Data
# ------------------------------------------------------------------------------------------------
def describe_image(image):
    scalars = image.GetPointData().GetScalars()
    return {
        "dimensions": list(image.GetDimensions()),
        "spacing": list(image.GetSpacing()),
        "origin": list(image.GetOrigin()),
        "scalar_type": scalars.GetDataTypeAsString(),
        "components": scalars.GetNumberOfComponents(),
        "scalar_range": list(scalars.GetRange()),
        "smallest_spacing": min(image.GetSpacing()),
    }


def read_image(vtk, path, reader_class="vtkXMLImageDataReader"):
    if not os.path.isfile(path):
        raise BenchmarkError("data file %s not found" % path)
    reader = getattr(vtk, reader_class)()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    if image is None or image.GetPointData().GetScalars() is None:
        raise BenchmarkError("%s has no point scalars" % path)
    if not image.GetDirectionMatrix().IsIdentity():
        # The GPU mapper measures distances in data units; equal to world units only here.
        raise BenchmarkError("%s has a direction matrix; the benchmark's unit conversion for "
                             "vtkGPUVolumeRayCastMapper assumes none" % path)
    return image


def derive_image(vtk, image, derivation):
    """The derived data set's image (see DERIVED_DATA_SETS), with VTK API both VTK versions
    have: exact copies of the voxels, so every process builds the same volume."""
    if derivation != DERIVED_DATA_SETS["engine-2c"][1]:
        raise BenchmarkError("unknown derivation %s" % derivation)
    flip = vtk.vtkImageFlip()
    flip.SetInputData(image)
    flip.SetFilteredAxis(0)
    both = vtk.vtkImageAppendComponents()
    both.AddInputData(image)
    both.AddInputConnection(flip.GetOutputPort())
    both.Update()
    out = vtk.vtkImageData()
    out.DeepCopy(both.GetOutput())
    out.GetPointData().GetScalars().SetName("scalars")
    return out


def read_data_set(vtk, data_dir, name):
    """(image, data info) of one of the benchmark's data sets: data_dir/<name>.vti, or a data set
    derived from one (DERIVED_DATA_SETS)."""
    base, derivation = DERIVED_DATA_SETS.get(name, (name, None))
    path = os.path.abspath(os.path.join(data_dir, base + ".vti"))
    if not os.path.isfile(path):
        raise BenchmarkError("data set %s not found at %s (use --data-dir)" % (base, path))
    image = read_image(vtk, path)
    if derivation:
        image = derive_image(vtk, image, derivation)
    stat = os.stat(path)
    info = {"name": name, "preset": base, "derivation": derivation,
            "file": os.path.basename(path), "path": path,
            "reader": "vtkXMLImageDataReader", "file_bytes": stat.st_size,
            "file_mtime_ns": stat.st_mtime_ns}
    info.update(describe_image(image))
    return image, info


def read_scene_volume(vtk, scene):
    """The image a scene description names, checked against what the description says it is."""
    data = scene["data"]
    image = read_image(vtk, data["path"], data["reader"])
    if data.get("derivation"):
        image = derive_image(vtk, image, data["derivation"])
    found = describe_image(image)
    for key in ("dimensions", "spacing", "scalar_type", "scalar_range"):
        if found[key] != data[key]:
            raise BenchmarkError("%s: %s is %s, the scene description says %s" % (
                data["path"], key, found[key], data[key]))
    return image


# ------------------------------------------------------------------------------------------------
# Transfer functions and shading
# ------------------------------------------------------------------------------------------------
def function_nodes(function, values_per_node):
    nodes = []
    for index in range(function.GetSize()):
        node = [0.0] * values_per_node
        function.GetNodeValue(index, node)
        nodes.append(node)
    return nodes


def describe_property(prop):
    """Everything of the property that the image depends on (part of the reference cache's key;
    keep its keys as they are, or every cached reference is recomputed)."""
    return {
        "opacity_nodes": function_nodes(prop.GetScalarOpacity(0), 4),
        "color_nodes": function_nodes(prop.GetRGBTransferFunction(0), 6),
        "scalar_opacity_unit_distance": prop.GetScalarOpacityUnitDistance(0),
        "shade": prop.GetShade(0),
        "ambient": prop.GetAmbient(0),
        "diffuse": prop.GetDiffuse(0),
        "specular": prop.GetSpecular(0),
        "specular_power": prop.GetSpecularPower(0),
        "interpolation": prop.GetInterpolationTypeAsString(),
    }


def describe_property_details(prop):
    """The rest of the property's settings that a renderer could read (at their defaults in
    the benchmark, written down so that a process of another VTK sets them the same)."""
    colour = prop.GetRGBTransferFunction(0)
    iso_values = prop.GetIsoSurfaceValues()
    return {
        "color_space": colour.GetColorSpace(),  # VTK_CTF_RGB = 0, the same in 9.2 and 9.7
        "color_clamping": colour.GetClamping(),
        "color_hsv_wrap": colour.GetHSVWrap(),
        "opacity_clamping": prop.GetScalarOpacity(0).GetClamping(),
        "independent_components": prop.GetIndependentComponents(),
        "iso_values": [iso_values.GetValue(index)
                       for index in range(iso_values.GetNumberOfContours())],
        # No gradient opacity (this project's mapper refuses one; VTK's mappers use a constant 1
        # where there is none). Set explicitly: vtkVolumeProperty::GetGradientOpacity(), which
        # VTK's mappers call, creates a default function, which the property then "has".
        "disable_gradient_opacity": 1,
    }


def make_preset_property(vtk, presets, data_info, transfer_function):
    """The property of one of the project's presets (vtkHybridVolumePresets), shaded."""
    prop = vtk.vtkVolumeProperty()
    low, high = data_info["scalar_range"]
    iso = transfer_function == "iso"
    name = data_info.get("preset", data_info["name"])
    if iso:
        threshold = presets.GetThreshold(name, low, high)
        prop.GetIsoSurfaceValues().SetValue(0, threshold + 0.01 * (high - low))
    kind = ("steep" if iso else "smooth" if transfer_function in FEATURE_TRANSFER_FUNCTIONS
            else transfer_function)
    if not presets.ApplyTransferFunction(prop, name, low, high, kind):
        raise BenchmarkError("no %s transfer function for %s" % (transfer_function,
                                                                 data_info["name"]))
    presets.ApplyShading(prop)
    return prop


def property_from_scene(vtk, scene):
    """A vtkVolumeProperty with exactly the scene description's nodes and shading."""
    described, details = scene["property"], scene["property_details"]
    prop = vtk.vtkVolumeProperty()
    opacity = vtk.vtkPiecewiseFunction()
    opacity.SetClamping(details["opacity_clamping"])
    for x, y, midpoint, sharpness in described["opacity_nodes"]:
        opacity.AddPoint(x, y, midpoint, sharpness)
    colour = vtk.vtkColorTransferFunction()
    colour.SetColorSpace(details["color_space"])
    colour.SetClamping(details["color_clamping"])
    colour.SetHSVWrap(details["color_hsv_wrap"])
    for x, red, green, blue, midpoint, sharpness in described["color_nodes"]:
        colour.AddRGBPoint(x, red, green, blue, midpoint, sharpness)
    prop.SetIndependentComponents(details["independent_components"])
    prop.SetDisableGradientOpacity(details.get("disable_gradient_opacity", 1))
    prop.SetScalarOpacity(opacity)
    prop.SetColor(colour)
    prop.SetScalarOpacityUnitDistance(described["scalar_opacity_unit_distance"])
    prop.SetShade(described["shade"])
    prop.SetAmbient(described["ambient"])
    prop.SetDiffuse(described["diffuse"])
    prop.SetSpecular(described["specular"])
    prop.SetSpecularPower(described["specular_power"])
    getattr(prop, "SetInterpolationTypeTo" + described["interpolation"].capitalize())()
    for index, value in enumerate(details["iso_values"]):
        prop.GetIsoSurfaceValues().SetValue(index, value)
    # Further components (independent): the same functions and shading as component 0.
    for component in range(1, scene["data"].get("components", 1)):
        more_opacity = vtk.vtkPiecewiseFunction()
        more_opacity.DeepCopy(opacity)
        more_colour = vtk.vtkColorTransferFunction()
        more_colour.DeepCopy(colour)
        prop.SetScalarOpacity(component, more_opacity)
        prop.SetColor(component, more_colour)
        prop.SetScalarOpacityUnitDistance(component, described["scalar_opacity_unit_distance"])
        prop.SetShade(component, described["shade"])
        prop.SetAmbient(component, described["ambient"])
        prop.SetDiffuse(component, described["diffuse"])
        prop.SetSpecular(component, described["specular"])
        prop.SetSpecularPower(component, described["specular_power"])
        prop.SetDisableGradientOpacity(component, details.get("disable_gradient_opacity", 1))
    if describe_property(prop) != described:
        raise BenchmarkError("the property built from the scene description differs from it: "
                             "%s against %s" % (describe_property(prop), described))
    return prop


def edit_transfer_function(prop):
    """Lowers the first non-zero scalar-opacity node by 2%; returns how to undo it."""
    opacity = prop.GetScalarOpacity(0)
    for index, node in enumerate(function_nodes(opacity, 4)):
        if node[1] > 0.0:
            edited = list(node)
            edited[1] = 0.98 * node[1]
            opacity.SetNodeValue(index, edited)
            return lambda: opacity.SetNodeValue(index, node)
    raise BenchmarkError("the transfer function has no visible node to edit")


# ------------------------------------------------------------------------------------------------
# Views and cameras
# ------------------------------------------------------------------------------------------------
def set_named_view(renderer, view, presets):
    """Puts the active camera in one of the benchmark's views of the volumes in `renderer`.

    axis: parallel projection, looking down -z with y up (the slice stack faces the viewer).
    oblique: perspective, the tests' view (vtkHybridVolumePresets.ApplyObliqueView: turned 35
    degrees about up and 25 about right).
    closeup: perspective from another oblique direction, the camera 1.2 bounding-sphere radii
    from the centre: near the data, which fills the window and reaches beyond it.
    """
    camera = renderer.GetActiveCamera()
    camera.SetViewAngle(30.0)
    if view == "oblique":
        presets.ApplyObliqueView(renderer, False)
        return
    camera.SetFocalPoint(0.0, 0.0, 0.0)
    camera.SetPosition(0.0, 0.0, 1.0)
    camera.SetViewUp(0.0, 1.0, 0.0)
    camera.SetParallelProjection(view == "axis")
    renderer.ResetCamera()
    if view == "closeup":
        camera.Azimuth(-50.0)
        camera.Elevation(20.0)
        bounds = renderer.ComputeVisiblePropBounds()
        radius = 0.5 * math.sqrt(sum((bounds[2 * a + 1] - bounds[2 * a]) ** 2 for a in range(3)))
        camera.Dolly(camera.GetDistance() / (1.2 * radius))
    elif view != "axis":
        raise BenchmarkError("unknown view %s" % view)
    camera.OrthogonalizeViewUp()
    renderer.ResetCameraClippingRange()


def camera_parameters(camera):
    def plain(value):
        return list(value) if isinstance(value, tuple) else value
    return {key: plain(getattr(camera, getter)()) for key, getter, _ in CAMERA_FIELDS}


def apply_camera_parameters(camera, parameters, azimuth_degrees=0.0):
    """Sets the camera of a scene description; then turns it by azimuth_degrees about its view
    up through the focal point (the small moves between still frames), keeping the clipping
    range."""
    for key, _, setter in CAMERA_FIELDS:
        value = parameters[key]
        arguments = value if isinstance(value, list) else [value]
        getattr(camera, setter)(*arguments)
    if azimuth_degrees:
        camera.Azimuth(azimuth_degrees)


# ------------------------------------------------------------------------------------------------
# The scene description
# ------------------------------------------------------------------------------------------------
def data_description(data_info):
    """The scene's "data": the file and what it holds; a derivation and the number of components
    only where there is one or more than one (so that the descriptions of the other cases, part
    of the reference cache's key, stay as they were)."""
    data = {key: data_info[key] for key in (
        "path", "reader", "file_bytes", "file_mtime_ns", "dimensions", "spacing", "origin",
        "scalar_type", "scalar_range", "smallest_spacing")}
    if data_info.get("derivation"):
        data["derivation"] = data_info["derivation"]
    if data_info.get("components", 1) != 1:
        data["components"] = data_info["components"]
    return data


def make_scene(data_info, transfer_function, view, prop, camera, window_size, background,
               sample_distances_voxels):
    """The scene description of one case (see the module's docstring)."""
    scene = {
        "format": SCENE_FORMAT,
        "id": case_id_of(data_info["name"], transfer_function, view),
        "dataset": data_info["name"],
        "transfer_function": transfer_function,
        "view": view,
        "data": data_description(data_info),
        "scalar_range": list(data_info["scalar_range"]),
        "property": describe_property(prop),
        "property_details": describe_property_details(prop),
        "blend_mode": BLEND_MODES.get(transfer_function, "composite"),
        # The renderer's default light: VTK creates one headlight (white, no ambient colour) at
        # the first Render of a renderer without lights, in both VTK versions used here.
        "lighting": "vtkRenderer automatic headlight",
        "camera": camera,
        "window": {"size": list(window_size), "background": list(background),
                   "multisamples": 0, "offscreen": True},
        # Sample distances in voxels; the world length is voxels x smallest spacing, given to
        # each mapper in its own units (world units, or data units for the GPU mapper: the same
        # here, as the data have no direction matrix and the volume matrix is the identity).
        "sample_distances_voxels": list(sample_distances_voxels),
        "sample_distance_unit_world": data_info["smallest_spacing"],
    }
    if transfer_function == "crop":
        scene["cropping"] = cropping_of(data_info)
    return scene


def cropping_of(data_info):
    """The crop case's cropping: the sub-volume of the data's bounds with x below the centre."""
    dims, spacing, origin = data_info["dimensions"], data_info["spacing"], data_info["origin"]
    planes = []
    for axis in range(3):
        low = origin[axis]
        high = origin[axis] + (dims[axis] - 1) * spacing[axis]
        planes += [low, 0.5 * (low + high) if axis == 0 else high]
    return {"planes": planes, "flags": SUB_VOLUME_FLAGS}


def apply_scene_to_mapper(mapper, scene):
    """The scene's blend mode and cropping, on any vtkVolumeMapper."""
    blend = scene.get("blend_mode", "composite")
    if blend == "iso-surface":
        mapper.SetBlendModeToIsoSurface()
    elif blend == "maximum-intensity":
        mapper.SetBlendModeToMaximumIntensity()
    elif blend != "composite":
        raise BenchmarkError("unknown blend mode %s" % blend)
    cropping = scene.get("cropping")
    if cropping:
        mapper.SetCroppingRegionPlanes(*cropping["planes"])
        mapper.SetCroppingRegionFlags(cropping["flags"])
        mapper.CroppingOn()


def world_sample_distance(scene, voxels):
    return voxels * scene["sample_distance_unit_world"]


def finite_or_none(value):
    """The value with every NaN or infinity replaced by None (JSON has neither)."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {key: finite_or_none(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [finite_or_none(item) for item in value]
    return value


def save_json(value, path):
    """Writes JSON atomically (a reader never sees half a file), NaN and infinity as null."""
    with open(path + ".tmp", "w") as output:
        json.dump(finite_or_none(value), output, indent=1, allow_nan=False)
    os.replace(path + ".tmp", path)


def load_json(path):
    with open(path) as source:
        return json.load(source)
