// Regression image of a real data set rendered with vtkHybridVolumeMapper:
//   --data aneurism|engine|cthead8  --tf steep|smooth|iso  --projection perspective|parallel
// (--tf iso: ISOSURFACE_BLEND at the data set's threshold, the paper's Figure 7, left column, with
// opaque surfaces; then at opacity 0.5, half of each pixel).
#include "hvTestScenes.h"

#include "vtkPiecewiseFunction.h"
#include "vtkRegressionTestImage.h"

#include <algorithm>
#include <cstdlib>

int TestHybridVolumeRealData(int argc, char* argv[])
{
  const std::string data = hvtest::option(argc, argv, "--data", "engine");
  const std::string tf = hvtest::option(argc, argv, "--tf", "steep");
  const bool parallel = hvtest::option(argc, argv, "--projection", "perspective") == "parallel";
  vtkSmartPointer<vtkImageData> image = hvtest::readDataSet(argc, argv, data);
  if (!image)
  {
    return EXIT_FAILURE;
  }
  vtkNew<vtkHybridVolumeMapper> mapper;
  const bool iso = tf == "iso";
  vtkSmartPointer<vtkVolume> volume =
    hvtest::makeVolume(image, mapper, data, iso ? "steep" : tf.c_str());
  if (iso)
  {
    hvtest::makeIsoSurface(image, mapper, volume, data);
  }
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkSmartPointer<vtkRenderWindow> window = hvtest::makeWindow(300, 300);
  window->AddRenderer(renderer);
  hvtest::obliqueView(renderer, parallel);
  window->Render();
  hvtest::printStatistics((data + " " + tf).c_str(), mapper);

  // The frame cast rays, fewer than one per pixel (pass 1 skipped the empty ones), and the
  // default step is half the smallest spacing.
  int failures = 0;
  const vtkIdType pixels = 300 * 300;
  if (mapper->GetLastRaysCast() <= 0 || mapper->GetLastRaysCast() >= pixels)
  {
    std::cerr << "rays cast " << mapper->GetLastRaysCast() << " not in (0, " << pixels << ")\n";
    ++failures;
  }
  const double* spacing = image->GetSpacing();
  const double expectedStep = 0.5 * std::min({ spacing[0], spacing[1], spacing[2] });
  if (std::abs(mapper->GetLastSampleDistance() - expectedStep) > 1e-12)
  {
    std::cerr << "sample distance " << mapper->GetLastSampleDistance() << ", expected "
              << expectedStep << "\n";
    ++failures;
  }
  // In iso-surface mode a ray that hits takes one shaded sample (the paper's Table 1 shows 1).
  if (iso && !(mapper->GetLastSamplesPerRay() > 0.0 && mapper->GetLastSamplesPerRay() <= 1.0))
  {
    std::cerr << "iso-surface samples per ray " << mapper->GetLastSamplesPerRay()
              << " not in (0, 1]\n";
    ++failures;
  }
  const vtkIdType samples = mapper->GetLastSamples(); // (the regression image may reuse it)
  const int result = vtkRegressionTestImage(window);
  if (iso)
  {
    // A surface has the scalar opacity at its value: at 0.5, every pixel half the opaque one's
    // (the background is black; 8-bit rounding), the same samples.
    const std::vector<unsigned char> opaque = hvtest::readPixels(window);
    const double value = volume->GetProperty()->GetIsoSurfaceValues()->GetValue(0);
    volume->GetProperty()->GetScalarOpacity()->AddPoint(value, 0.5);
    window->Render();
    const std::vector<unsigned char> half = hvtest::readPixels(window);
    int worst = 0;
    int lit = 0;
    for (std::size_t i = 0; i < opaque.size(); ++i)
    {
      worst = std::max(worst, std::abs(2 * static_cast<int>(half[i]) - opaque[i]));
      lit += opaque[i] > 100 ? 1 : 0;
    }
    std::cout << "iso opacity 0.5: largest |2 half - opaque| " << worst << " over " << lit
              << " bright channels, samples " << mapper->GetLastSamples() << " (opaque " << samples
              << ")\n";
    if (worst > 2 || lit < 1000 || mapper->GetLastSamples() != samples)
    {
      ++failures;
    }
  }
  return (failures == 0 && result != vtkTesting::FAILED) ? EXIT_SUCCESS : EXIT_FAILURE;
}
