// Dependent components (issue 9), as vtkVolumeProperty defines them with IndependentComponents
// off: 2 components, the colour from component 0 through the colour function and the opacity
// (and the shading's gradient) from component 1 through the scalar opacity; 4 components
// (unsigned char), RGB from components 0-2 and the opacity from component 3. Each renders as its
// reference (>= 40 dB) and, unshaded, as vtkFixedPointVolumeRayCastMapper does (which implements
// both, within its known departures from the model: on these scenes it is 46-48 dB from the
// reference, so ours must be within 40 dB of it). Skipping stays lossless. Maximum intensity of
// dependent and of independent components as that mapper renders it (no reference: the optical
// model defines the intensity modes for one component). Independent components: their own
// functions, weights, shading, tail, bisection and warnings. 3 dependent components, 4 of another
// type than unsigned char and average intensity of components are errors (nothing drawn).
#include "hvTestScenes.h"

#include "vtkColorTransferFunction.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkFloatArray.h"
#include "vtkHybridVolumeImageCompare.h"
#include "vtkPiecewiseFunction.h"
#include "vtkShortArray.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <functional>

namespace
{
using hvtest::psnr;

/// VTK's fixed-point ray caster at full quality for `image`: one ray per pixel, a fine step.
vtkSmartPointer<vtkFixedPointVolumeRayCastMapper> fixedPointMapper(vtkImageData* image)
{
  auto fixed = vtkSmartPointer<vtkFixedPointVolumeRayCastMapper>::New();
  fixed->SetInputData(image);
  fixed->SetAutoAdjustSampleDistances(0);
  fixed->SetLockSampleDistanceToInputSpacing(0);
  fixed->SetSampleDistance(0.1);
  fixed->SetImageSampleDistance(1.0);
  return fixed;
}

constexpr int Nx = 24;
constexpr int Ny = 22;
constexpr int Nz = 20;

double ball(int i, int j, int k)
{
  const double x = i - 11.5;
  const double y = j - 10.5;
  const double z = k - 9.5;
  return std::round(200.0 * std::exp(-(x * x + y * y + z * z) / 30.0));
}

vtkSmartPointer<vtkImageData> makeImage(
  vtkDataArray* scalars, const std::vector<std::function<double(int, int, int)>>& components)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(Nx, Ny, Nz);
  scalars->SetNumberOfComponents(static_cast<int>(components.size()));
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(Nx) * Ny * Nz);
  scalars->SetName("components");
  for (int k = 0; k < Nz; ++k)
    for (int j = 0; j < Ny; ++j)
      for (int i = 0; i < Nx; ++i)
        for (std::size_t c = 0; c < components.size(); ++c)
        {
          scalars->SetComponent(i + Nx * (j + Ny * k), static_cast<int>(c), components[c](i, j, k));
        }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

}

double slab(int i, int j, int)
{
  return std::abs(i - 0.5 * j - 5.0) < 2.5 ? 150.0 : 10.0;
}

double ring(int i, int j, int k)
{
  const double r = std::sqrt((i - 11.5) * (i - 11.5) + (j - 10.5) * (j - 10.5));
  return std::round(
    200.0 * std::exp(-(r - 7.0) * (r - 7.0) / 4.0) * std::exp(-(k - 9.5) * (k - 9.5) / 20.0));
}

/// Component c's functions: its own colours and opacities.
void setComponent(vtkVolumeProperty* property, int c, double weight, bool shade)
{
  static const double colors[4][2][4] = { { { 0, 1, .2, .1 }, { 200, 1, .9, .5 } },
    { { 0, .1, .3, 1 }, { 150, .3, .8, 1 } }, { { 0, .1, 1, .2 }, { 200, .9, 1, .2 } },
    { { 0, 1, 0, 1 }, { 100, 1, 1, 1 } } };
  static const double opacities[4][3][2] = { { { 0, 0 }, { 40, 0 }, { 200, .6 } },
    { { 0, 0 }, { 100, 0 }, { 150, .4 } }, { { 0, 0 }, { 60, 0 }, { 200, .8 } },
    { { 0, 0 }, { 50, 0 }, { 100, .2 } } };
  vtkNew<vtkColorTransferFunction> color;
  for (const auto& node : colors[c])
  {
    color->AddRGBPoint(node[0], node[1], node[2], node[3]);
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  for (const auto& node : opacities[c])
  {
    opacity->AddPoint(node[0], node[1]);
  }
  property->SetColor(c, color);
  property->SetScalarOpacity(c, opacity);
  property->SetScalarOpacityUnitDistance(c, 1.5);
  property->SetComponentWeight(c, weight);
  property->SetShade(c, shade ? 1 : 0);
  property->SetDisableGradientOpacity(c, 1);
}

/// Independent components: each with its own functions, weight and shading; extinctions and
/// emissions add, weighted (optical model, "Components").
int independentComponents(vtkRenderWindow* window, vtkRenderer* renderer, vtkVolume* volume,
  vtkHybridVolumeMapper* mapper, vtkTest::ErrorObserver* errors)
{
  int failures = 0;
  vtkNew<vtkVolumeProperty> property;
  property->SetInterpolationTypeToLinear();
  property->IndependentComponentsOn();
  vtkSmartPointer<vtkVolumeProperty> saved = volume->GetProperty();
  volume->SetProperty(property);
  const std::function<double(int, int, int)> fields[4] = { ball, slab, ring,
    [](int, int, int k) { return 5.0 * k; } };
  auto render = [&](vtkImageData* image, double& againstReference)
  {
    mapper->SetInputData(image);
    errors->Clear();
    window->Render();
    vtkSmartPointer<vtkImageData> ours = hvtest::grabImage(window);
    vtkNew<vtkHybridVolumeReference> reference;
    againstReference = !errors->GetError() && reference->Compute(renderer, volume)
      ? psnr(ours, reference->GetOutput())
      : 0.0;
    return ours;
  };

  // 2, 3 and 4 components (short, float, unsigned char), weights below 1, odd ones shaded.
  vtkNew<vtkShortArray> twoValues;
  vtkNew<vtkFloatArray> threeValues;
  vtkNew<vtkUnsignedCharArray> fourValues;
  vtkDataArray* arrays[3] = { twoValues, threeValues, fourValues };
  for (int n = 2; n <= 4; ++n)
  {
    std::vector<std::function<double(int, int, int)>> components(fields, fields + n);
    vtkSmartPointer<vtkImageData> image = makeImage(arrays[n - 2], components);
    for (int c = 0; c < n; ++c)
    {
      setComponent(property, c, c == 1 ? 0.6 : (c == 3 ? 0.5 : 1.0), c % 2 == 1);
    }
    // Shaded at each step's two Gauss points (the default), as the one-component ray: closer to
    // the reference than at the steps' middles (measured 2.0-2.6 dB).
    double onePoint = 0.0;
    mapper->SetShadingPointsPerStep(1);
    render(image, onePoint);
    mapper->SetShadingPointsPerStep(2);
    double againstReference = 0.0;
    render(image, againstReference);
    hvtest::BoundedAndFull frames;
    hvtest::renderBoundedAndFull(window, mapper, frames);
    std::cout << n << " independent components (" << arrays[n - 2]->GetDataTypeAsString()
              << "): " << againstReference << " dB against the reference (" << onePoint
              << " dB shaded at the steps' middles), skipping "
              << (frames.identical() ? "lossless" : "NOT LOSSLESS")
              << " (pass-1 bounds: " << frames.boundedSamples << " samples, " << frames.fullSamples
              << " entry to exit, " << mapper->GetLastBricksLeapt() << " bricks leapt)\n";
    if (againstReference < 40.0 || !(againstReference >= onePoint + 1.0) ||
      !frames.identical() ||
      (n < 4 && !(frames.boundedSamples < frames.fullSamples)) || // component 3 fills the box
      mapper->GetLastBricksLeapt() == 0)
    {
      ++failures;
    }
  }

  // Weight 0 removes a component: as the other one alone (one component, its functions).
  vtkNew<vtkShortArray> pairValues;
  vtkSmartPointer<vtkImageData> pair = makeImage(pairValues, { ball, slab });
  setComponent(property, 0, 1.0, true);
  setComponent(property, 1, 0.0, true);
  double pairAgainstReference = 0.0;
  vtkSmartPointer<vtkImageData> weighted = render(pair, pairAgainstReference);
  vtkNew<vtkShortArray> aloneValues;
  vtkSmartPointer<vtkImageData> alone = makeImage(aloneValues, { ball });
  double aloneAgainstReference = 0.0;
  vtkSmartPointer<vtkImageData> single = render(alone, aloneAgainstReference);
  const double weightZero = psnr(weighted, single);
  std::cout << "component 1 weighted 0: " << weightZero << " dB against component 0 alone ("
            << pairAgainstReference << " and " << aloneAgainstReference
            << " dB against the references)\n";
  if (weightZero < 45.0 || pairAgainstReference < 40.0)
  {
    ++failures;
  }

  // VTK's fixed-point mapper combines overlapping components its own way (colour the sum of
  // w a c, opacity the sum of (w a)^2 over the sum of w a, per sample), not as the model's added
  // extinctions; where no sample holds two components (the ball and the far slab apart) it is
  // the model too. Unshaded, weight 1: apart it must agree with ours within its known departures
  // from the model (36 dB: 46-48 dB on the dependent scenes above, less on these steeper
  // opacities), and overlapping it must agree clearly less (its rule, not ours, differs).
  auto againstFixed = [&](vtkImageData* image, double& againstReference)
  {
    vtkSmartPointer<vtkImageData> ours = render(image, againstReference);
    vtkSmartPointer<vtkFixedPointVolumeRayCastMapper> fixed = fixedPointMapper(image);
    volume->SetMapper(fixed);
    window->Render();
    vtkSmartPointer<vtkImageData> vtkImage = hvtest::grabImage(window);
    volume->SetMapper(mapper);
    return psnr(ours, vtkImage);
  };
  setComponent(property, 0, 1.0, false);
  setComponent(property, 1, 1.0, false);
  vtkNew<vtkShortArray> apartValues;
  vtkSmartPointer<vtkImageData> apart = makeImage(apartValues,
    { [](int i, int j, int k) { return i < 14 ? ball(i, j, k) : 0.0; },
      [](int i, int, int) { return i > 18 ? 150.0 : 10.0; } });
  double apartAgainstReference = 0.0;
  const double apartFixed = againstFixed(apart, apartAgainstReference);
  double overlapAgainstReference = 0.0;
  const double overlapFixed = againstFixed(pair, overlapAgainstReference);
  std::cout << "components apart: " << apartAgainstReference
            << " dB against the reference, vtkFixedPointVolumeRayCastMapper against ours "
            << apartFixed << " dB; overlapping: " << overlapAgainstReference
            << " dB against the reference, the fixed-point mapper against ours " << overlapFixed
            << " dB\n";
  if (apartAgainstReference < 40.0 || overlapAgainstReference < 40.0 || apartFixed < 36.0 ||
    !(overlapFixed < apartFixed - 6.0))
  {
    ++failures;
  }

  // Maximum intensity of independent components: each component's maximum, their weighted
  // colours and opacities added (vtkFixedPointVolumeRayCastMapper's rule), against that mapper;
  // not component 0's alone; pass-1 bounds and leaping lossless; average intensity an error.
  {
    setComponent(property, 0, 1.0, false);
    setComponent(property, 1, 0.7, false);
    mapper->SetBlendModeToMaximumIntensity();
    // (No reference: the optical model defines the intensity modes for one component.)
    auto frame = [&](vtkImageData* image)
    {
      mapper->SetInputData(image);
      window->Render();
      return hvtest::grabImage(window);
    };
    errors->Clear();
    vtkSmartPointer<vtkImageData> mip = frame(pair);
    const std::string mipError = errors->GetError() ? errors->GetErrorMessage() : "";
    hvtest::BoundedAndFull mipFrames;
    hvtest::renderBoundedAndFull(window, mapper, mipFrames);
    vtkSmartPointer<vtkFixedPointVolumeRayCastMapper> fixed = fixedPointMapper(pair);
    fixed->SetBlendModeToMaximumIntensity();
    volume->SetMapper(fixed);
    window->Render();
    vtkSmartPointer<vtkImageData> vtkMip = hvtest::grabImage(window);
    volume->SetMapper(mapper);
    setComponent(property, 1, 0.0, false);
    vtkSmartPointer<vtkImageData> firstOnly = frame(pair);
    mapper->SetBlendModeToAverageIntensity();
    errors->Clear();
    window->Render();
    const std::string averageError = errors->GetError() ? errors->GetErrorMessage() : "";
    mapper->SetBlendModeToComposite();
    const double mipAgainstFixed = psnr(mip, vtkMip);
    const double mipAgainstFirst = psnr(mip, firstOnly);
    std::cout << "independent components, maximum intensity: vtkFixedPointVolumeRayCastMapper "
              << mipAgainstFixed << " dB from ours, component 0 alone " << mipAgainstFirst
              << " dB, skipping " << (mipFrames.identical() ? "lossless" : "NOT LOSSLESS")
              << " (pass-1 bounds: " << mipFrames.boundedSamples << " samples, "
              << mipFrames.fullSamples << " entry to exit) " << mipError
              << "; average intensity: " << averageError;
    if (!mipError.empty() || mipAgainstFixed < 35.0 ||
      !(mipAgainstFirst < mipAgainstFixed - 6.0) || !mipFrames.identical() ||
      averageError.find("not supported with multi-component scalars") == std::string::npos)
    {
      ++failures;
    }
  }

  // Steep opacities (each component's rising from 0 to 0.9 over 4 of its values; the ball shaded):
  // surfaces inside the steps, which are bisected as one component's are (RefinementThreshold)
  // and weighed by their self-attenuation. Against the reference, with refinement (the default)
  // and without (threshold 0, one sample per step): clearly closer with; skipping lossless.
  // Behind the surfaces the rays' tail (TailOpacity, default 0.95) strides as one component's
  // does: fewer samples than with no tail (1), as close to the reference within 1 dB, and
  // skipping (which lands on the strides' samples) lossless.
  for (int c = 0; c < 2; ++c)
  {
    setComponent(property, c, 1.0, c == 0);
    vtkNew<vtkPiecewiseFunction> steep;
    steep->AddPoint(0.0, 0.0);
    steep->AddPoint(c == 0 ? 98.0 : 118.0, 0.0);
    steep->AddPoint(c == 0 ? 102.0 : 122.0, 0.9);
    steep->AddPoint(255.0, 0.9);
    property->SetScalarOpacity(c, steep);
  }
  vtkNew<vtkShortArray> steepValues;
  vtkSmartPointer<vtkImageData> steepPair = makeImage(steepValues, { ball, ring });
  const double threshold = mapper->GetRefinementThreshold();
  double refined = 0.0;
  render(steepPair, refined);
  const vtkIdType refinedSamples = mapper->GetLastSamples();
  hvtest::BoundedAndFull steepFrames;
  hvtest::renderBoundedAndFull(window, mapper, steepFrames);
  mapper->SetRefinementThreshold(0.0);
  double unrefined = 0.0;
  render(steepPair, unrefined);
  const vtkIdType unrefinedSamples = mapper->GetLastSamples();
  mapper->SetRefinementThreshold(threshold);
  const double tail = mapper->GetTailOpacity();
  mapper->SetTailOpacity(1.0);
  double noTail = 0.0;
  render(steepPair, noTail);
  const vtkIdType noTailSamples = mapper->GetLastSamples();
  mapper->SetTailOpacity(tail);
  std::cout << "steep components: " << refined << " dB against the reference bisected ("
            << refinedSamples << " samples), " << unrefined << " dB one sample per step ("
            << unrefinedSamples << "), " << noTail << " dB with no tail (" << noTailSamples
            << "), skipping " << (steepFrames.identical() ? "lossless" : "NOT LOSSLESS") << "\n";
  if (refined < 40.0 || !(refined >= unrefined + 4.0) || !(refinedSamples > unrefinedSamples) ||
    !steepFrames.identical() || !(refinedSamples < noTailSamples) || !(refined >= noTail - 1.0))
  {
    ++failures;
  }

  // The culling function and the alpha test cull one component's values: with independent
  // components each is a warning (once), and the image is the one without it.
  window->Render();
  const std::vector<unsigned char> plain = hvtest::readPixels(window);
  vtkNew<vtkTest::ErrorObserver> warnings;
  const unsigned long observer = mapper->AddObserver(vtkCommand::WarningEvent, warnings);
  vtkNew<vtkPiecewiseFunction> cullEverything;
  cullEverything->AddPoint(0.0, 0.0);
  cullEverything->AddPoint(255.0, 0.0);
  const char* settings[2] = { "AlphaTestThreshold", "CullingFunction" };
  for (const char* setting : settings)
  {
    warnings->Clear();
    const bool alphaTest = setting == settings[0];
    if (alphaTest)
    {
      mapper->SetAlphaTestThreshold(0.95);
    }
    else
    {
      mapper->SetCullingFunction(cullEverything);
    }
    window->Render();
    const std::string warning = warnings->GetWarning() ? warnings->GetWarningMessage() : "";
    const bool same = hvtest::readPixels(window) == plain;
    mapper->SetAlphaTestThreshold(0.0);
    mapper->SetCullingFunction(nullptr);
    std::cout << setting << " with independent components: "
              << (same ? "the same image" : "ANOTHER IMAGE") << ", warning: " << warning;
    if (!same || warning.find(setting) == std::string::npos)
    {
      ++failures;
    }
  }
  mapper->RemoveObserver(observer);
  volume->SetProperty(saved);
  return failures;
}

int TestHybridVolumeComponents(int, char*[])
{
  int failures = 0;
  vtkNew<vtkHybridVolumeMapper> mapper;
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(20.0, 0.0);
  opacity->AddPoint(120.0, 0.3);
  opacity->AddPoint(200.0, 0.7);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(1.5);
  property->SetInterpolationTypeToLinear();
  property->IndependentComponentsOff();
  // VTK's mappers give the property a (constant) gradient opacity function when they render.
  property->DisableGradientOpacityOn();
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(0.1, 0.1, 0.2);
  vtkSmartPointer<vtkRenderWindow> window = hvtest::makeWindow(96, 96);
  window->AddRenderer(renderer);
  vtkNew<vtkTest::ErrorObserver> errors;
  mapper->AddObserver(vtkCommand::ErrorEvent, errors);
  const int background[3] = { 26, 26, 51 };

  vtkNew<vtkShortArray> twoValues;
  vtkSmartPointer<vtkImageData> two = makeImage(twoValues,
    { [](int i, int, int) { return 10.0 * i; },
      [](int i, int j, int k) { return ball(i, j, k); } });
  vtkNew<vtkUnsignedCharArray> fourValues;
  vtkSmartPointer<vtkImageData> four = makeImage(fourValues,
    { [](int i, int, int) { return 10.0 * i; }, [](int, int j, int) { return 12.0 * j; },
      [](int, int, int k) { return 255.0 - 12.0 * k; },
      [](int i, int j, int k) { return ball(i, j, k); } });
  mapper->SetInputData(two);
  renderer->ResetCamera();
  hvtest::obliqueView(renderer, false);

  for (vtkImageData* image : { two.Get(), four.Get() })
  {
    const int n = image->GetPointData()->GetScalars()->GetNumberOfComponents();
    color->RemoveAllPoints();
    color->AddRGBPoint(0.0, 0.2, 0.3, 1.0);
    color->AddRGBPoint(230.0, 1.0, 0.6, 0.1); // component 0 of the 2-component data
    mapper->SetInputData(image);
    for (int shade = 0; shade < 2; ++shade)
    {
      property->SetShade(shade);
      errors->Clear();
      window->Render();
      const std::string error = errors->GetError() ? errors->GetErrorMessage() : "";
      vtkSmartPointer<vtkImageData> ours = hvtest::grabImage(window);
      const std::size_t covered = hvtest::coveredPixels(hvtest::readPixels(window), background);
      vtkNew<vtkHybridVolumeReference> reference;
      const bool referenced = reference->Compute(renderer, volume);
      const double againstReference = referenced ? psnr(ours, reference->GetOutput()) : 0.0;
      hvtest::BoundedAndFull frames;
      hvtest::renderBoundedAndFull(window, mapper, frames);
      std::cout << n << " dependent components" << (shade ? ", shaded" : "") << ": "
                << againstReference << " dB against the reference, " << covered
                << " pixels covered, skipping "
                << (frames.identical() ? "lossless" : "NOT LOSSLESS") << " " << error;
      if (!error.empty() || !referenced || againstReference < 40.0 || covered < 1000 ||
        !frames.identical())
      {
        ++failures;
      }
      if (!shade)
      {
        vtkSmartPointer<vtkFixedPointVolumeRayCastMapper> fixed = fixedPointMapper(image);
        volume->SetMapper(fixed);
        window->Render();
        vtkSmartPointer<vtkImageData> vtkImage = hvtest::grabImage(window);
        volume->SetMapper(mapper);
        const double againstFixed = psnr(ours, vtkImage);
        const double fixedAgainstReference =
          referenced ? psnr(vtkImage, reference->GetOutput()) : 0.0;
        std::cout << "; vtkFixedPointVolumeRayCastMapper against ours " << againstFixed
                  << " dB, against the reference " << fixedAgainstReference << " dB";
        if (againstFixed < 40.0)
        {
          ++failures;
        }

        // Maximum intensity of dependent components: the opacity component's maximum, coloured
        // by the components at its point, as vtkFixedPointVolumeRayCastMapper renders it (its
        // samples are on its own step's lattice, the maximum's point as found there); not the
        // colour function of the opacity component, and lossless skipping.
        mapper->SetBlendModeToMaximumIntensity();
        fixed->SetBlendModeToMaximumIntensity();
        errors->Clear();
        window->Render();
        const std::string mipError = errors->GetError() ? errors->GetErrorMessage() : "";
        vtkSmartPointer<vtkImageData> mip = hvtest::grabImage(window);
        hvtest::BoundedAndFull mipFrames;
        hvtest::renderBoundedAndFull(window, mapper, mipFrames);
        volume->SetMapper(fixed);
        window->Render();
        vtkSmartPointer<vtkImageData> vtkMip = hvtest::grabImage(window);
        volume->SetMapper(mapper);
        // The opacity component alone (one component: the colour function over it).
        vtkNew<vtkShortArray> opacityOnly;
        vtkSmartPointer<vtkImageData> alone =
          makeImage(opacityOnly, { [](int i, int j, int k) { return ball(i, j, k); } });
        mapper->SetInputData(alone);
        window->Render();
        vtkSmartPointer<vtkImageData> aloneMip = hvtest::grabImage(window);
        mapper->SetInputData(image);
        mapper->SetBlendModeToComposite();
        const double mipAgainstFixed = psnr(mip, vtkMip);
        const double mipAgainstAlone = psnr(mip, aloneMip);
        std::cout << "; maximum intensity: vtkFixedPointVolumeRayCastMapper against ours "
                  << mipAgainstFixed << " dB, the opacity component alone " << mipAgainstAlone
                  << " dB, skipping " << (mipFrames.identical() ? "lossless" : "NOT LOSSLESS")
                  << " " << mipError;
        if (!mipError.empty() || mipAgainstFixed < 35.0 ||
          !(mipAgainstAlone < mipAgainstFixed - 6.0) || !mipFrames.identical())
        {
          ++failures;
        }
      }
      std::cout << "\n";
    }
  }
  property->ShadeOff();
  failures += independentComponents(window, renderer, volume, mapper, errors);

  // What is not supported is an error, nothing drawn.
  vtkNew<vtkShortArray> fourShorts;
  vtkNew<vtkShortArray> fiveValues;
  vtkNew<vtkUnsignedCharArray> threeValues;
  const struct
  {
    const char* what;
    vtkSmartPointer<vtkImageData> image;
    bool independent;
    const char* expected;
  } cases[] = {
    { "5 independent components", makeImage(fiveValues, { ball, ball, ball, ball, ball }), true,
      "at most 4 independent components" },
    { "3 dependent components", makeImage(threeValues, { ball, ball, ball }), false,
      "must be 2 or 4" },
    { "4 short components", makeImage(fourShorts, { ball, ball, ball, ball }), false,
      "must be unsigned char" },
  };
  for (const auto& c : cases)
  {
    property->SetIndependentComponents(c.independent);
    mapper->SetInputData(c.image);
    errors->Clear();
    window->Render();
    const std::string message = errors->GetError() ? errors->GetErrorMessage() : "";
    std::cout << c.what << ": " << message << "\n";
    if (message.find(c.expected) == std::string::npos ||
      hvtest::coveredPixels(hvtest::readPixels(window), background) != 0)
    {
      ++failures;
    }
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
