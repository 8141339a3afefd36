// Accuracy against the optical model's reference (vtkHybridVolumeReference), measured with
// vtkHybridVolumeImageCompare on 128x128 windows: the mapper at default settings reaches, on the
// aneurism, the engine, the CT head and the stent, steep and smooth, perspective and parallel,
// no less than 1 dB under what the ray caster of December 2026 reached (floors below, all above
// 48 dB: a change that loses accuracy on any of these views fails, as one that shaded
// a refined step as a whole lost 3.3 dB on the CT head's steep perspective view); at least 2 dB
// more on the smooth ones than with each step shaded at its middle only (ShadingPointsPerStep
// 1), and no less on the steep ones; and skipping is lossless by the error filter (bounded
// against entry-to-exit: at most 1/255).
#include "hvTestScenes.h"

#include <cstdio>
#include <map>
#include <string>

using namespace hvtest;

int TestHybridVolumeAccuracy(int argc, char* argv[])
{
  int failures = 0;
  vtkNew<vtkHybridVolumeImageCompare> filter;
  // Per view (data, transfer function, projection): the PSNR of commit 138e14a's ray caster
  // less 1 dB, rounded down to half a decibel (it reached 49.8-62.4 dB).
  const std::map<std::string, double> floors = {
    { "aneurism steep perspective", 48.5 }, { "aneurism steep parallel", 51.0 },
    { "aneurism smooth perspective", 57.5 }, { "aneurism smooth parallel", 58.0 },
    { "engine steep perspective", 52.5 }, { "engine steep parallel", 53.5 },
    { "engine smooth perspective", 53.5 }, { "engine smooth parallel", 52.5 },
    { "cthead8 steep perspective", 56.0 }, { "cthead8 steep parallel", 52.5 },
    { "cthead8 smooth perspective", 57.5 }, { "cthead8 smooth parallel", 57.0 },
    { "stent steep perspective", 51.5 }, { "stent steep parallel", 53.0 },
    { "stent smooth perspective", 61.0 }, { "stent smooth parallel", 60.5 },
  };
  for (const char* data : { "aneurism", "engine", "cthead8", "stent" })
  {
    Scene scene;
    if (!scene.load(argc, argv, data, 128))
    {
      return 1;
    }
    for (const char* tf : { "steep", "smooth" })
    {
      for (bool parallel : { false, true })
      {
        scene.set(data, tf, parallel);
        scene.mapper->UsePassOneBoundsOn();
        vtkSmartPointer<vtkImageData> bounded = scene.render();
        vtkSmartPointer<vtkImageData> reference = scene.reference(1.0 / 16.0);
        if (!reference)
        {
          return 1;
        }
        compare(bounded, reference, filter);
        const double psnr = filter->GetPSNR();
        const char* projection = parallel ? "parallel" : "perspective";
        const double floor = floors.at(std::string(data) + " " + tf + " " + projection);
        std::printf("%-8s %-6s %-11s: %.1f dB (floor %.1f), max %.0f/255, bad %.2f%%", data, tf,
          projection, psnr, floor, filter->GetMaximumDifference(),
          100.0 * filter->GetBadPixelFraction());
        failures += psnr >= floor ? 0 : 1;

        // The default two-point shading of a step (its Gauss points) against one point (its
        // middle): on the smooth functions (semi-transparent material, where the shading inside
        // a step is most of the error) at least 2 dB closer to the reference; on the steep ones
        // (surfaces, located by sub-steps) no further from it.
        if (scene.mapper->GetShadingPointsPerStep() != 2)
        {
          std::printf("\nthe default ShadingPointsPerStep is not 2\n");
          ++failures;
        }
        scene.mapper->SetShadingPointsPerStep(1);
        compare(scene.render(), reference, filter);
        const double midpoint = filter->GetPSNR();
        scene.mapper->SetShadingPointsPerStep(2);
        std::printf("; middle only: %.1f dB", midpoint);
        const bool smooth = std::string(tf) == "smooth";
        failures += psnr >= midpoint + (smooth ? 2.0 : -0.1) ? 0 : 1;

        scene.mapper->UsePassOneBoundsOff();
        vtkSmartPointer<vtkImageData> full = scene.render();
        compare(bounded, full, filter);
        std::printf("; bounded vs entry-to-exit: max %.0f/255\n", filter->GetMaximumDifference());
        failures += filter->GetMaximumDifference() <= 1.0 ? 0 : 1;
      }
    }
  }
  return failures == 0 ? 0 : 1;
}
