// Several renderers in one window, and a window resize: each viewport shows exactly the image the
// same scene gives alone in a window of the viewport's size (within 1/255), before and after the
// resize, in an offscreen window and in an on-screen one; the two-viewport window matches its
// baseline.
#include "hvTestScenes.h"

#include "vtkRegressionTestImage.h"

namespace
{
/// Pixels of the sub-rectangle [x0, x0 + w) x [0, h) of an RGB image of width `width`.
std::vector<unsigned char> crop(
  const std::vector<unsigned char>& image, int width, int x0, int w, int h)
{
  std::vector<unsigned char> out;
  for (int y = 0; y < h; ++y)
  {
    const auto row = image.begin() + 3 * (static_cast<std::size_t>(y) * width + x0);
    out.insert(out.end(), row, row + 3 * w);
  }
  return out;
}
}

int TestHybridVolumeViewports(int argc, char* argv[])
{
  const char* names[2] = { "engine", "cthead8" };
  vtkSmartPointer<vtkImageData> images[2];
  vtkNew<vtkHybridVolumeMapper> mappers[2];
  vtkSmartPointer<vtkVolume> volumes[2];
  vtkNew<vtkRenderer> renderers[2];
  vtkSmartPointer<vtkRenderWindow> window = hvtest::makeWindow(240, 120);
  for (int v = 0; v < 2; ++v)
  {
    images[v] = hvtest::readDataSet(argc, argv, names[v]);
    if (!images[v])
    {
      return EXIT_FAILURE;
    }
    volumes[v] = hvtest::makeVolume(images[v], mappers[v], names[v], v == 0 ? "steep" : "smooth");
    renderers[v]->AddVolume(volumes[v]);
    renderers[v]->SetViewport(0.5 * v, 0.0, 0.5 * (v + 1), 1.0);
    renderers[v]->SetBackground(0.1 * v, 0.0, 0.2);
    window->AddRenderer(renderers[v]);
    hvtest::obliqueView(renderers[v], v == 1);
  }

  int failures = 0;
  vtkSmartPointer<vtkRenderWindow> alone = hvtest::makeWindow(120, 120);
  for (int size : { 120, 150 })
  {
    window->SetSize(2 * size, size);
    window->Render();
    const std::vector<unsigned char> both = hvtest::readPixels(window);
    for (int v = 0; v < 2; ++v)
    {
      // The same renderer (camera, background) alone in a window of the viewport's size.
      window->RemoveRenderer(renderers[v]);
      renderers[v]->SetViewport(0.0, 0.0, 1.0, 1.0);
      alone->SetSize(size, size);
      alone->AddRenderer(renderers[v]);
      alone->Render();
      const std::vector<unsigned char> reference = hvtest::readPixels(alone);
      alone->RemoveRenderer(renderers[v]);
      renderers[v]->SetViewport(0.5 * v, 0.0, 0.5 * (v + 1), 1.0);
      window->AddRenderer(renderers[v]);

      const int difference =
        hvtest::maxDifference(crop(both, 2 * size, v * size, size, size), reference);
      std::cout << "viewport " << v << " (" << names[v] << ") at " << size << "x" << size
                << ": max difference to rendering alone " << difference << "/255\n";
      if (difference > 1)
      {
        ++failures;
      }
    }
  }
  // The same scene in an on-screen window (under Xvfb here) gives the same pixels.
  window->Render();
  const std::vector<unsigned char> offscreen = hvtest::readPixels(window);
  vtkNew<vtkRenderWindow> onscreen;
  onscreen->SetMultiSamples(0);
  onscreen->SetOffScreenRendering(0);
  onscreen->SetSize(window->GetSize());
  for (int v = 0; v < 2; ++v)
  {
    window->RemoveRenderer(renderers[v]);
    onscreen->AddRenderer(renderers[v]);
  }
  onscreen->Render();
  const int onscreenDifference = hvtest::maxDifference(hvtest::readPixels(onscreen), offscreen);
  std::cout << "on-screen against offscreen window: max difference " << onscreenDifference
            << "/255\n";
  failures += onscreenDifference <= 1 ? 0 : 1;
  for (int v = 0; v < 2; ++v)
  {
    onscreen->RemoveRenderer(renderers[v]);
    window->AddRenderer(renderers[v]);
  }
  window->Render();
  const int result = vtkRegressionTestImage(window);
  return (failures == 0 && result != vtkTesting::FAILED) ? EXIT_SUCCESS : EXIT_FAILURE;
}
