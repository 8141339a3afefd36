// Two transfer functions (paper section 4): pass 1 classifies with the culling function, pass 2
// shades with the property's. And culling of data with more than 8 bits is conservative: a
// transfer function whose visible window is narrower than one of pass 1's 256 value bins gives
// the image of the unculled ray caster (int16 cranium and stent, uint16 walnut).
#include "hvTestScenes.h"

#include "vtkColorTransferFunction.h"
#include "vtkPiecewiseFunction.h"

int TestHybridVolumeCulling(int argc, char* argv[])
{
  int failures = 0;
  vtkNew<vtkRenderer> renderer;
  vtkSmartPointer<vtkRenderWindow> window = hvtest::makeWindow(160, 160);
  window->AddRenderer(renderer);

  // 1. The culling function decides what pass 1 keeps.
  {
    vtkSmartPointer<vtkImageData> image = hvtest::readDataSet(argc, argv, "engine");
    if (!image)
    {
      return EXIT_FAILURE;
    }
    vtkNew<vtkHybridVolumeMapper> mapper;
    vtkSmartPointer<vtkVolume> volume = hvtest::makeVolume(image, mapper, "engine", "smooth");
    renderer->AddVolume(volume);
    hvtest::obliqueView(renderer, false);
    window->Render();
    const std::vector<unsigned char> shaded = hvtest::readPixels(window);
    const vtkIdType samples = mapper->GetLastSamples();
    // A culling function equal to the property's opacity changes nothing.
    mapper->SetCullingFunction(volume->GetProperty()->GetScalarOpacity());
    window->Render();
    const int same = hvtest::maxDifference(hvtest::readPixels(window), shaded);
    std::cout << "culling = scalar opacity: max difference " << same << "/255\n";
    failures += same == 0 ? 0 : 1;
    // A culling function that keeps only the densest material (above 180) culls the rest:
    // fewer samples, and the image changes.
    vtkNew<vtkPiecewiseFunction> dense;
    dense->AddPoint(0.0, 0.0);
    dense->AddPoint(180.0, 0.0);
    dense->AddPoint(181.0, 1.0);
    dense->AddPoint(255.0, 1.0);
    mapper->SetCullingFunction(dense);
    window->Render();
    const int culled = hvtest::maxDifference(hvtest::readPixels(window), shaded);
    std::cout << "culling above 180: samples " << mapper->GetLastSamples() << " vs " << samples
              << ", max difference " << culled << "/255\n";
    failures += (mapper->GetLastSamples() < samples && culled > 10) ? 0 : 1;
    renderer->RemoveAllViewProps();
  }

  // 2. Narrow windows on 16-bit data: the bounded image equals the unbounded one.
  const struct
  {
    const char* data;
    double centre;
  } cases[] = { { "cranium", 1504.0 }, { "stent", 380.0 }, { "walnut", 9000.0 } };
  for (const auto& c : cases)
  {
    vtkSmartPointer<vtkImageData> image = hvtest::readDataSet(argc, argv, c.data);
    if (!image)
    {
      return EXIT_FAILURE;
    }
    double range[2];
    image->GetPointData()->GetScalars()->GetRange(range);
    const double bin = (range[1] - range[0]) / 256.0;
    const double halfWindow = 0.25 * bin; // visible only within half a bin
    vtkNew<vtkHybridVolumeMapper> mapper;
    vtkSmartPointer<vtkVolume> volume = hvtest::makeVolume(image, mapper, c.data, "steep");
    vtkNew<vtkPiecewiseFunction> window1;
    window1->AddPoint(range[0], 0.0);
    window1->AddPoint(c.centre - halfWindow, 0.0);
    window1->AddPoint(c.centre, 0.8);
    window1->AddPoint(c.centre + halfWindow, 0.0);
    window1->AddPoint(range[1], 0.0);
    volume->GetProperty()->SetScalarOpacity(window1);
    renderer->AddVolume(volume);
    hvtest::obliqueView(renderer, false);
    hvtest::BoundedAndFull frames;
    hvtest::renderBoundedAndFull(window, mapper, frames);
    const std::vector<unsigned char>& bounded = frames.bounded;
    const vtkIdType fullSamples = frames.fullSamples;
    const int black[3] = { 0, 0, 0 };
    const int difference = hvtest::maxDifference(frames.full, bounded);
    std::cout << c.data << " (" << image->GetPointData()->GetScalars()->GetDataTypeAsString()
              << ", bin " << bin << "): window " << 2 * halfWindow << " wide at " << c.centre
              << ": max difference " << difference << "/255, samples " << mapper->GetLastSamples()
              << " vs " << fullSamples << ", " << hvtest::coveredPixels(bounded, black)
              << " pixels show material\n";
    failures += difference <= 1 ? 0 : 1;
    failures += hvtest::coveredPixels(bounded, black) > 100 ? 0 : 1; // the window shows something
    failures += mapper->GetLastSamples() < fullSamples ? 0 : 1;
    renderer->RemoveAllViewProps();
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
