// Accuracy against the optical model's reference (vtkHybridVolumeReference), measured with
// vtkHybridVolumeImageCompare on 128x128 windows: the mapper at default settings reaches at least
// 40 dB PSNR on the aneurism and the engine, steep and smooth, perspective and parallel, at least
// 2 dB more on the smooth ones than with each step shaded at its middle only
// (ShadingPointsPerStep 1), and no less on the steep ones; and
// skipping is lossless by the error filter (bounded against entry-to-exit: at most 1/255).
#include "hvTestScenes.h"

#include <cstdio>
#include <string>

using namespace hvtest;

int TestHybridVolumeAccuracy(int argc, char* argv[])
{
  int failures = 0;
  vtkNew<vtkHybridVolumeImageCompare> filter;
  for (const char* data : { "aneurism", "engine" })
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
        std::printf("%-8s %-6s %-11s: %.1f dB, max %.0f/255, bad %.2f%%", data, tf,
          parallel ? "parallel" : "perspective", psnr, filter->GetMaximumDifference(),
          100.0 * filter->GetBadPixelFraction());
        failures += psnr >= 40.0 ? 0 : 1;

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
