// Accuracy against the optical model's reference (vtkHybridVolumeReference), measured with
// vtkHybridVolumeImageCompare on 128x128 windows: the mapper at default settings reaches at least
// 40 dB PSNR on the aneurism and the engine, steep and smooth, perspective and parallel; and
// skipping is lossless by the error filter (bounded against entry-to-exit: at most 1/255).
#include "hvTestScenes.h"

#include <cstdio>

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
