// The intensity blend modes on real data, --mode max|min|average|additive (optical model, "Blend
// modes"): the mapper's image against the reference of that mode (>= 40 dB PSNR); against VTK's
// own mappers in the same process (vtkFixedPointVolumeRayCastMapper for maximum and minimum
// intensity, vtkGPUVolumeRayCastMapper for all four), reported with bounds that their documented
// departures from the model justify; the mode changes the image (not the composite one); skipping
// (pass-1 bounds, leaping) leaves the image bit-identical with fewer samples; average mode honours
// AverageIPScalarRange; and the regression image.
#include "hvTestScenes.h"

#include "vtkColorTransferFunction.h"
#include "vtkExtractVOI.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRegressionTestImage.h"

#include <cmath>
#include <cstdio>

namespace
{
constexpr int WindowSize = 96;

struct BlendCase
{
  std::string data;
  int blendMode = vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
  double averageRange[2] = { VTK_DOUBLE_MIN, VTK_DOUBLE_MAX };
  double unitDistance = 1.0;
};

/// The scene's transfer functions: a colour ramp and an opacity that each mode shows well.
void setTransferFunctions(vtkVolumeProperty* property, int mode, double low, double high)
{
  const double w = high - low;
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(low, 0.1, 0.1, 0.4);
  color->AddRGBPoint(low + 0.3 * w, 0.9, 0.4, 0.2);
  color->AddRGBPoint(low + 0.6 * w, 1.0, 0.9, 0.5);
  color->AddRGBPoint(high, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  if (mode == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND)
  {
    // Dark values opaque (airways, ventricles), bright ones faint.
    opacity->AddPoint(low, 1.0);
    opacity->AddPoint(low + 0.5 * w, 0.5);
    opacity->AddPoint(high, 0.1);
  }
  else
  {
    // Nothing below a quarter of the range (air, the aneurism's background), then a ramp.
    opacity->AddPoint(low, 0.0);
    opacity->AddPoint(low + 0.25 * w, 0.0);
    opacity->AddPoint(low + 0.6 * w, 0.6);
    opacity->AddPoint(high, 1.0);
  }
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  // Shading is on, as the presets have it: the intensity modes do not shade (nor do VTK's).
  vtkHybridVolumePresets::ApplyShading(property);
}

/// Renders `window` with `volume`'s mapper replaced by `mapper` and grabs it.
vtkSmartPointer<vtkImageData> renderWith(
  vtkRenderWindow* window, vtkVolume* volume, vtkAbstractVolumeMapper* mapper)
{
  volume->SetMapper(mapper);
  window->Render();
  return hvtest::grabImage(window);
}

struct Measures
{
  double psnr = 0.0;
  double max = 0.0;
  double bad = 0.0;
};

Measures measure(vtkImageData* image, vtkImageData* reference)
{
  vtkNew<vtkHybridVolumeImageCompare> filter;
  hvtest::compare(image, reference, filter);
  return { filter->GetPSNR(), filter->GetMaximumDifference(), filter->GetBadPixelFraction() };
}

void print(const char* label, const Measures& m)
{
  std::printf("  %-38s %6.1f dB, max %3.0f/255, bad %5.2f%%\n", label, m.psnr, m.max, 100.0 * m.bad);
}
}

int TestHybridVolumeBlendModes(int argc, char* argv[])
{
  const std::string which = hvtest::option(argc, argv, "--mode", "max");
  BlendCase c;
  if (which == "max")
  {
    c.data = "aneurism";
    c.blendMode = vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
  }
  else if (which == "min")
  {
    c.data = "cthead8";
    c.blendMode = vtkVolumeMapper::MINIMUM_INTENSITY_BLEND;
  }
  else if (which == "average")
  {
    c.data = "cthead8";
    c.blendMode = vtkVolumeMapper::AVERAGE_INTENSITY_BLEND;
    c.averageRange[0] = 60.0; // leave the air out of the average
    c.averageRange[1] = 255.0;
  }
  else if (which == "additive")
  {
    c.data = "aneurism";
    c.blendMode = vtkVolumeMapper::ADDITIVE_BLEND;
    c.unitDistance = 20.0; // so that the brightest vessels stay below saturation
  }
  else
  {
    std::cerr << "unknown --mode " << which << "\n";
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkImageData> image = hvtest::readDataSet(argc, argv, c.data);
  if (!image)
  {
    return EXIT_FAILURE;
  }
  if (c.blendMode == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND)
  {
    // The inside of the head: around it every ray's minimum would be the air.
    vtkNew<vtkExtractVOI> voi;
    voi->SetInputData(image);
    voi->SetVOI(70, 185, 60, 190, 25, 75);
    voi->Update();
    image = voi->GetOutput();
  }
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range);

  int failures = 0;
  vtkNew<vtkHybridVolumeMapper> mapper;
  mapper->SetInputData(image);
  mapper->SetBlendMode(c.blendMode);
  mapper->SetAverageIPScalarRange(c.averageRange);
  vtkNew<vtkVolumeProperty> property;
  setTransferFunctions(property, c.blendMode, range[0], range[1]);
  property->SetScalarOpacityUnitDistance(c.unitDistance);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkSmartPointer<vtkRenderWindow> window = hvtest::makeWindow(WindowSize, WindowSize);
  window->AddRenderer(renderer);
  std::printf("%s: %s, blend mode %d\n", which.c_str(), c.data.c_str(), mapper->GetBlendMode());

  // Skipping is lossless: every skip off against both on, perspective and parallel, two brick
  // sizes (fine bricks of 2 cells, and odd bricks without fine ones).
  for (bool parallel : { true, false })
  {
    hvtest::obliqueView(renderer, parallel);
    for (int brickSize : { 8, 3 })
    {
      mapper->SetBrickSize(brickSize);
      hvtest::BoundedAndFull frames;
      hvtest::renderBoundedAndFull(window, mapper, frames);
      std::printf("  %-11s brick size %d: samples %lld skipping vs %lld entry-to-exit, %s\n",
        parallel ? "parallel" : "perspective", brickSize,
        static_cast<long long>(frames.boundedSamples), static_cast<long long>(frames.fullSamples),
        frames.identical() ? "bit-identical" : "DIFFERENT");
      if (!frames.identical() || hvtest::maxDifference(frames.full, frames.bounded) != 0)
      {
        std::cerr << "  skipping changed the image\n";
        ++failures;
      }
      if (!(frames.boundedSamples < frames.fullSamples))
      {
        std::cerr << "  skipping took no fewer samples\n";
        ++failures;
      }
    }
  }
  mapper->SetBrickSize(8);

  // Against the reference of the mode, oblique parallel view (the regression image's).
  hvtest::obliqueView(renderer, true);
  window->Render();
  hvtest::printStatistics("  hybrid", mapper);
  vtkSmartPointer<vtkImageData> hybrid = renderWith(window, volume, mapper);
  vtkNew<vtkHybridVolumeReference> referenceFilter;
  if (!referenceFilter->Compute(renderer, volume))
  {
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkImageData> reference = referenceFilter->GetOutput();
  const Measures ours = measure(hybrid, reference);
  print("hybrid vs reference:", ours);
  failures += ours.psnr >= 40.0 ? 0 : 1;

  // The mode is not ignored: the composite image of the same scene is far from it.
  mapper->SetBlendModeToComposite();
  const Measures composite = measure(renderWith(window, volume, mapper), hybrid);
  print("composite vs this mode:", composite);
  if (!(composite.psnr < 30.0 && composite.max >= 40.0))
  {
    std::cerr << "  the mode looks like composite blending\n";
    ++failures;
  }
  mapper->SetBlendMode(c.blendMode);

  // VTK's mappers, same data, transfer functions and camera, the same step (half a voxel), full
  // image sampling, no jittering. Their departures from the model: both take the extremum of
  // their samples only (no search between them; the GPU mapper from its own start, through 8-bit
  // textures), so thin vessels and dark gaps a few samples wide differ on their edges (our own
  // ray caster without that search measured 43.5 dB (maximum) and 53.5 dB (minimum) against the
  // reference, the GPU mapper 44.4 and 40.9). The fixed-point mapper departs further, both ways
  // (5% of the pixels brighter, 4% darker than the reference by more than 2/255), with no
  // sub-pixel shift or blur of the reference explaining it (its fixed-point ray stepping and
  // 15-bit tables are the likely causes; not traced further): 28.6 dB (maximum) and 30.0 dB
  // (minimum) against the reference. Bounds: 25 dB
  // for the fixed-point mapper, 35 dB for the GPU mapper's extremum (measured 44.4 and 40.9) and
  // 50 dB for its integrals (average and additive, measured 58.5 and 66.0).
  // (A property of their own, the same functions: VTK's mappers give the one they read a gradient
  // opacity function.)
  vtkNew<vtkVolumeProperty> peerProperty;
  setTransferFunctions(peerProperty, c.blendMode, range[0], range[1]);
  peerProperty->SetScalarOpacityUnitDistance(c.unitDistance);
  vtkNew<vtkVolume> peerVolume;
  peerVolume->SetProperty(peerProperty);
  renderer->RemoveAllViewProps();
  renderer->AddVolume(peerVolume);
  if (c.blendMode == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ||
    c.blendMode == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND)
  {
    vtkNew<vtkFixedPointVolumeRayCastMapper> fixedPoint;
    fixedPoint->SetInputData(image);
    fixedPoint->SetBlendMode(c.blendMode);
    fixedPoint->AutoAdjustSampleDistancesOff();
    fixedPoint->SetSampleDistance(0.5);
    fixedPoint->SetImageSampleDistance(1.0);
    vtkSmartPointer<vtkImageData> peer = renderWith(window, peerVolume, fixedPoint);
    const Measures vsPeer = measure(hybrid, peer);
    print("hybrid vs vtkFixedPointVolumeRayCast:", vsPeer);
    print("vtkFixedPointVolumeRayCast vs reference:", measure(peer, reference));
    failures += vsPeer.psnr >= 25.0 ? 0 : 1;
  }
  {
    vtkNew<vtkGPUVolumeRayCastMapper> gpu;
    gpu->SetInputData(image);
    gpu->SetBlendMode(c.blendMode);
    gpu->SetAverageIPScalarRange(c.averageRange);
    gpu->AutoAdjustSampleDistancesOff();
    gpu->SetSampleDistance(0.5);
    gpu->SetUseJittering(0);
    vtkSmartPointer<vtkImageData> peer = renderWith(window, peerVolume, gpu);
    const Measures vsPeer = measure(hybrid, peer);
    print("hybrid vs vtkGPUVolumeRayCast:", vsPeer);
    print("vtkGPUVolumeRayCast vs reference:", measure(peer, reference));
    const bool extremum = c.blendMode == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ||
      c.blendMode == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND;
    failures += vsPeer.psnr >= (extremum ? 35.0 : 50.0) ? 0 : 1;
    gpu->ReleaseGraphicsResources(window);
  }
  renderer->RemoveAllViewProps();
  renderer->AddVolume(volume);

  if (c.blendMode == vtkVolumeMapper::AVERAGE_INTENSITY_BLEND)
  {
    // AverageIPScalarRange: the whole range gives another image (the air counts), which the
    // reference of that range confirms; a range beside the data leaves every pixel empty.
    mapper->SetAverageIPScalarRange(VTK_DOUBLE_MIN, VTK_DOUBLE_MAX);
    vtkSmartPointer<vtkImageData> whole = renderWith(window, volume, mapper);
    referenceFilter->Compute(renderer, volume);
    const Measures wholeVsReference = measure(whole, referenceFilter->GetOutput());
    print("whole range vs its reference:", wholeVsReference);
    failures += wholeVsReference.psnr >= 40.0 ? 0 : 1;
    const Measures wholeVsRange = measure(whole, hybrid);
    print("whole range vs [60, 255]:", wholeVsRange);
    failures += wholeVsRange.max >= 20.0 ? 0 : 1;
    mapper->SetAverageIPScalarRange(range[1] + 1.0, range[1] + 100.0);
    window->Render();
    const std::vector<unsigned char> empty = hvtest::readPixels(window);
    const int black[3] = { 0, 0, 0 };
    const std::size_t covered = hvtest::coveredPixels(empty, black);
    std::printf("  range beside the data: %zu pixels covered\n", covered);
    failures += covered == 0 ? 0 : 1;
    mapper->SetAverageIPScalarRange(c.averageRange);
  }

  window->Render();
  const int result = vtkRegressionTestImage(window);
  return (failures == 0 && result != vtkTesting::FAILED) ? EXIT_SUCCESS : EXIT_FAILURE;
}
