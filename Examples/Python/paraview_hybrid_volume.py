#!/usr/bin/env pvpython
"""Show a volume as "Hybrid Volume" in ParaView (pvpython, or mpiexec -n N pvbatch), write a
screenshot and print the last frame's statistics.

    pvpython paraview_hybrid_volume.py [volume.vti] [--plugin path/to/HybridVolume.so]
        [--output image.png] [--size 512] [--sample-distance 0] [--threads 0] [--frames 3]
        [--compare-volume [--volume-mode Smart|"Ray Cast Only"|"GPU Based"]]

Without a file it shows ParaView's Wavelet source. The plugin is loaded from --plugin, or
already loaded at start-up from a folder on PV_PLUGIN_PATH (ParaView loads the plugins it finds
there, on every process). With --compare-volume, the same scene is also rendered by
ParaView's own "Volume" representation, and both frame times are printed. Under
`mpiexec -n 2 pvbatch`, each rank renders its piece and IceT composites them in visibility order.
"""
import argparse
import time

from paraview import simple as pv


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("volume", nargs="?", help="a .vti file (default: the Wavelet source)")
    parser.add_argument("--plugin", help="the plugin's library (default: from PV_PLUGIN_PATH)")
    parser.add_argument("--output", default="hybrid_volume.png")
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--sample-distance", type=float, default=0.0,
                        help="world units between samples (0: half the smallest spacing)")
    parser.add_argument("--compare-volume", action="store_true",
                        help="also time ParaView's own 'Volume' representation")
    parser.add_argument("--frames", type=int, default=3, help="timed frames per representation")
    parser.add_argument("--threads", type=int, default=0,
                        help="ray-casting threads per process (0: all hardware threads)")
    parser.add_argument("--volume-mode", default="Smart",
                        choices=["Smart", "Ray Cast Only", "GPU Based"],
                        help="ParaView's 'Volume' VolumeRenderingMode for --compare-volume")
    args = parser.parse_args()

    if args.plugin:
        pv.LoadPlugin(args.plugin, remote=False, ns=globals())
    if args.volume:
        source = pv.XMLImageDataReader(FileName=[args.volume])
    else:
        source = pv.Wavelet(WholeExtent=[-31, 32, -31, 32, -31, 32])
    source.UpdatePipeline()
    array = source.PointData.keys()[0]

    view = pv.CreateRenderView()
    view.ViewSize = [args.size, args.size]
    view.OrientationAxesVisibility = 0
    display = pv.Show(source, view)
    if "Hybrid Volume" not in display.Representation.Available:
        raise SystemExit("No 'Hybrid Volume' representation: load the HybridVolume plugin "
                         "(--plugin path/to/HybridVolume.so, or its folder on PV_PLUGIN_PATH)")
    display.SetRepresentationType("Hybrid Volume")
    pv.ColorBy(display, ("POINTS", array))
    display.RescaleTransferFunctionToDataRange(True, False)
    lut = pv.GetColorTransferFunction(array)
    lut.ApplyPreset("Cool to Warm", True)
    pwf = pv.GetOpacityTransferFunction(array)
    low, high = source.PointData[array].GetRange()
    pwf.Points = [low, 0.0, 0.5, 0.0,
                  low + 0.3 * (high - low), 0.0, 0.5, 0.0,
                  high, 0.6, 0.5, 0.0]
    display.Shade = 1
    # The mapper's own settings ("Hybrid Volume" group of the Properties panel).
    display.HybridVolumeSampleDistance = args.sample_distance
    display.HybridVolumeNumberOfThreads = args.threads
    display.HybridVolumeInteractiveMode = "Automatic"  # interactive frames preview, still cast
    view.ResetCamera()
    view.CameraPosition = [p + d for p, d in zip(view.CameraFocalPoint, [2.2, -1.4, 1.6])]
    view.ResetCamera()

    def time_frames(label):
        times = []
        for i in range(args.frames):
            view.CameraPosition = [c + 0.01 * (i + 1) for c in view.CameraPosition]
            start = time.perf_counter()
            pv.Render(view)
            times.append(time.perf_counter() - start)
        times.sort()
        print("%s: median frame %.3f s over %d frames" % (label, times[len(times) // 2], args.frames))

    time_frames("Hybrid Volume")
    display.UpdatePropertyInformation()
    print("last frame: total %.3f s, pass 1 %.3f s, read-back %.3f s, rays %.3f s, display %.3f s"
          % tuple(display.GetPropertyValue("HybridVolumeLast%sTime" % p)
                  for p in ("Total", "PassOne", "ReadBack", "RayCast", "Display")))
    print("           %d rays, %.1f samples per ray, sample distance %.3g"
          % (display.GetPropertyValue("HybridVolumeLastRaysCast"),
             display.GetPropertyValue("HybridVolumeLastSamplesPerRay"),
             display.GetPropertyValue("HybridVolumeLastSampleDistance")))
    pv.SaveScreenshot(args.output, view, ImageResolution=[args.size, args.size])
    print("Wrote %s" % args.output)
    if args.compare_volume:
        display.SetRepresentationType("Volume")
        display.VolumeRenderingMode = args.volume_mode
        time_frames("Volume (ParaView's own, %s)" % args.volume_mode)


if __name__ == "__main__":
    main()
