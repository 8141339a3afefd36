#!/usr/bin/env python3
"""Render a volume with vtkHybridVolumeMapper from Python, in a window or to a PNG file.

    /usr/bin/python3 render_volume.py [volume.vti|.mha|.mhd|.nrrd] [--output image.png]
        [--size 512] [--transfer-function steep|smooth] [--parallel] [--no-shade]
        [--frames 3] [--turn 0.5] [--window]

Needs the project's Python package on PYTHONPATH (build/lib/python3.11/site-packages, or the
install tree's). Prints the per-pass times of the paper's Table 1 for each frame. The camera
turns by --turn degrees between frames and reaches the view at the last frame (the one written),
so that every frame casts its rays; a frame whose inputs are all unchanged reuses the last image
and is labelled "reused" (--turn 0 shows it). The summary is that of the last ray-cast frame.
"""
import argparse
import os
import sys
import time

import vtk  # noqa: F401
from vtkmodules.vtkIOImage import vtkMetaImageReader, vtkNrrdReader, vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLImageDataReader
from vtkmodules.vtkImagingCore import vtkRTAnalyticSource
from vtkmodules.vtkRenderingCore import (vtkRenderWindow, vtkRenderWindowInteractor, vtkRenderer,
                                         vtkVolume, vtkVolumeProperty, vtkWindowToImageFilter)
import vtkmodules.vtkInteractionStyle  # noqa: F401
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

from hybridvolume import vtkHybridVolumeMapper, vtkHybridVolumePresets

READERS = {".vti": vtkXMLImageDataReader, ".mha": vtkMetaImageReader, ".mhd": vtkMetaImageReader,
           ".nrrd": vtkNrrdReader, ".nhdr": vtkNrrdReader}


def read_volume(path):
    reader_class = READERS.get(os.path.splitext(path)[1].lower())
    if reader_class is None:
        sys.exit("unknown volume format: %s (use .vti, .mha, .mhd or .nrrd)" % path)
    reader = reader_class()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutputDataObject(0)
    if image is None or image.GetPointData().GetScalars() is None:
        sys.exit("could not read a volume with scalars from %s" % path)
    return image


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    default_data = os.path.join(os.environ.get("HYBRIDVOLUME_DATA", os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared", "data")),
        "aneurism.vti")
    parser.add_argument("volume", nargs="?", default=default_data)
    parser.add_argument("--output", default=None)
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--transfer-function", choices=["steep", "smooth"], default="smooth")
    parser.add_argument("--parallel", action="store_true")
    parser.add_argument("--no-shade", action="store_true")
    parser.add_argument("--frames", type=int, default=3)
    parser.add_argument("--turn", type=float, default=0.5,
                        help="degrees the camera turns between frames (0: a fixed camera)")
    parser.add_argument("--window", action="store_true")
    args = parser.parse_args()
    if not args.window and not args.output:
        args.output = "hybridvolume.png"

    if os.path.exists(args.volume):
        image, name = read_volume(args.volume), args.volume
    else:
        print("No data file at %s: rendering the built-in analytic volume "
              "(vtkRTAnalyticSource, 128^3) instead." % args.volume)
        source = vtkRTAnalyticSource()
        source.SetWholeExtent(-63, 64, -63, 64, -63, 64)
        source.Update()
        image, name = source.GetOutput(), "analytic"
    low, high = image.GetPointData().GetScalars().GetRange()
    print("Volume %s: %s, %s, range %g .. %g" % (
        name, " x ".join(map(str, image.GetDimensions())),
        image.GetPointData().GetScalars().GetDataTypeAsString(), low, high))

    mapper = vtkHybridVolumeMapper()
    mapper.SetInputData(image)
    prop = vtkVolumeProperty()
    vtkHybridVolumePresets.ApplyTransferFunction(prop, name, low, high, args.transfer_function)
    vtkHybridVolumePresets.ApplyShading(prop)
    prop.SetShade(not args.no_shade)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)

    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    window = vtkRenderWindow()
    window.SetSize(args.size, args.size)
    window.SetMultiSamples(0)
    window.SetOffScreenRendering(0 if args.window else 1)
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.SetParallelProjection(args.parallel)
    renderer.ResetCamera()
    camera.Azimuth(35)
    camera.Elevation(25)
    camera.OrthogonalizeViewUp()
    renderer.ResetCameraClippingRange()

    frames = max(1, args.frames)
    camera.Azimuth((frames - 1) * args.turn)  # the last frame is at the view itself
    renderer.ResetCameraClippingRange()

    print("frame  kind      render s  #Smp  TexRnd  ZbOps  RayCast  Display  Total  (seconds, "
          "%dx%d, camera turning %g degrees a frame)" % (args.size, args.size, args.turn))
    last_ray_cast, reused = None, 0
    for frame in range(frames):
        if frame > 0 and args.turn:
            camera.Azimuth(-args.turn)
            renderer.ResetCameraClippingRange()
        start = time.perf_counter()
        window.Render()
        seconds = time.perf_counter() - start
        if mapper.GetLastFrameReused():
            # Nothing was cast: the pass figures would be zeros, not this view's cost.
            reused += 1
            print("%5d  %-8s %9.3f %5s %7s %6s %8s %8s %6s" % ((frame, "reused", seconds) +
                                                              ("-",) * 6))
            continue
        preview = mapper.GetLastFrameWasPreview()
        print("%5d  %-8s %9.3f %5.1f %7.3f %6.3f %8.3f %8.3f %6.3f" % (
            frame, "preview" if preview else "ray cast", seconds, mapper.GetLastSamplesPerRay(),
            mapper.GetLastPassOneTime(), mapper.GetLastReadBackTime(),
            mapper.GetLastRayCastTime(), mapper.GetLastDisplayTime(), mapper.GetLastTotalTime()))
        if not preview:
            last_ray_cast = (frame, mapper.GetLastRaysCast(), mapper.GetLastSamples(),
                             mapper.GetLastSamplesPerRay(), mapper.GetLastOracleSamplesPerRay())
    if reused:
        print("%d frame(s) reused the image before them (inputs unchanged; --turn moves the "
              "camera between frames)" % reused)
    if last_ray_cast:
        print("last ray-cast frame (%d): rays cast %d, samples %d (%.1f per ray; an ideal "
              "skipper would take %.1f)" % last_ray_cast)
    else:
        print("no frame cast rays")

    if args.output:
        grab = vtkWindowToImageFilter()
        grab.SetInput(window)
        grab.ReadFrontBufferOff()
        writer = vtkPNGWriter()
        writer.SetFileName(args.output)
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()
        print("Wrote %s" % args.output)
    if args.window:
        interactor = vtkRenderWindowInteractor()
        interactor.SetRenderWindow(window)
        interactor.Start()
    return 0


if __name__ == "__main__":
    sys.exit(main())
