// Dependent components (issue 9), as vtkVolumeProperty defines them with IndependentComponents
// off: 2 components, the colour from component 0 through the colour function and the opacity
// (and the shading's gradient) from component 1 through the scalar opacity; 4 components
// (unsigned char), RGB from components 0-2 and the opacity from component 3. Each renders as its
// reference (>= 40 dB) and, unshaded, as vtkFixedPointVolumeRayCastMapper does (which implements
// both, within its known departures from the model: on these scenes it is 46-48 dB from the
// reference, so ours must be within 40 dB of it). Skipping stays lossless. Independent components,
// 3 components and 4 components of another type are errors (nothing drawn).
#include "hvTestScenes.h"

#include "vtkColorTransferFunction.h"
#include "vtkFixedPointVolumeRayCastMapper.h"
#include "vtkHybridVolumeImageCompare.h"
#include "vtkPiecewiseFunction.h"
#include "vtkShortArray.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <functional>

namespace
{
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

double psnr(vtkImageData* a, vtkImageData* b)
{
  vtkNew<vtkHybridVolumeImageCompare> compare;
  hvtest::compare(a, b, compare);
  return compare->GetPSNR();
}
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
        // VTK's fixed-point ray caster, one ray per pixel, a fine step.
        vtkNew<vtkFixedPointVolumeRayCastMapper> fixed;
        fixed->SetInputData(image);
        fixed->SetAutoAdjustSampleDistances(0);
        fixed->SetLockSampleDistanceToInputSpacing(0);
        fixed->SetSampleDistance(0.1);
        fixed->SetImageSampleDistance(1.0);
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
      }
      std::cout << "\n";
    }
  }
  property->ShadeOff();

  // What is not supported is an error, nothing drawn.
  vtkNew<vtkShortArray> fourShorts;
  vtkNew<vtkUnsignedCharArray> threeValues;
  const struct
  {
    const char* what;
    vtkSmartPointer<vtkImageData> image;
    bool independent;
    const char* expected;
  } cases[] = {
    { "independent components", two, true, "independent components are not supported" },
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
