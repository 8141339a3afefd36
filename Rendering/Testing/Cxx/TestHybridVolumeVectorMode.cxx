// vtkSmartVolumeMapper's vector modes (VectorMode, VectorComponent), which ParaView's "Volume"
// uses for an array of several components (the colour map's vector mode: Magnitude by default).
// MAGNITUDE renders the components' magnitude as one-component data: the same pixels as the
// magnitude given as a one-component array, its reference the same, and close to
// vtkSmartVolumeMapper's own image in that mode; COMPONENT renders one component alone
// (independent components), as that component given alone; DISABLED renders the components
// (another image); dependent components are rendered as they are in COMPONENT mode; a change of
// the data remakes the magnitude; settings clamp as vtkSmartVolumeMapper's do.
#include "hvTestScenes.h"

#include "vtkColorTransferFunction.h"
#include "vtkFloatArray.h"
#include "vtkHybridVolumeImageCompare.h"
#include "vtkPiecewiseFunction.h"
#include "vtkSmartVolumeMapper.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <iostream>

namespace
{
using hvtest::psnr;

constexpr int Nx = 24;
constexpr int Ny = 22;
constexpr int Nz = 20;

/// Component c of voxel (i, j, k) of the test's vectors (a ball, a slab, a ramp), times `scale`.
double vectorComponent(int c, int i, int j, int k, double scale)
{
  const double x = i - 11.5;
  const double y = j - 10.5;
  const double z = k - 9.5;
  const double value = c == 0 ? 180.0 * std::exp(-(x * x + y * y + z * z) / 30.0)
    : c == 1                  ? (std::abs(i - 0.5 * j - 5.0) < 2.5 ? 120.0 : 5.0)
                              : 4.0 * k;
  return scale * value;
}

/// The vectors (3 components), or one of their components, or their magnitude (component -1).
vtkSmartPointer<vtkImageData> makeImage(int component, double scale = 1.0)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(Nx, Ny, Nz);
  vtkNew<vtkFloatArray> values;
  values->SetName("vectors");
  values->SetNumberOfComponents(component == 3 ? 3 : 1);
  values->SetNumberOfTuples(static_cast<vtkIdType>(Nx) * Ny * Nz);
  for (int k = 0; k < Nz; ++k)
    for (int j = 0; j < Ny; ++j)
      for (int i = 0; i < Nx; ++i)
      {
        const vtkIdType id = i + Nx * (j + Ny * k);
        double sum = 0.0;
        for (int c = 0; c < 3; ++c)
        {
          const double v = vectorComponent(c, i, j, k, scale);
          // As float, as the array holds it: the magnitude of the stored components.
          const double stored = static_cast<float>(v);
          sum += stored * stored;
          if (component == 3)
          {
            values->SetComponent(id, c, v);
          }
          else if (component == c)
          {
            values->SetValue(id, static_cast<float>(v));
          }
        }
        if (component == -1)
        {
          values->SetValue(id, static_cast<float>(std::sqrt(sum)));
        }
      }
  image->GetPointData()->SetScalars(values);
  return image;
}

}

int TestHybridVolumeVectorMode(int, char*[])
{
  int failures = 0;
  auto check = [&](bool ok, const std::string& what)
  {
    std::cout << (ok ? "ok: " : "FAILED: ") << what << "\n";
    failures += ok ? 0 : 1;
  };
  vtkNew<vtkHybridVolumeMapper> mapper;
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.2, 0.3, 1.0);
  color->AddRGBPoint(120.0, 0.3, 1.0, 0.4);
  color->AddRGBPoint(240.0, 1.0, 0.6, 0.1);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(60.0, 0.0);
  opacity->AddPoint(150.0, 0.3);
  opacity->AddPoint(240.0, 0.8);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(1.5);
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();
  property->IndependentComponentsOn();
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkSmartPointer<vtkRenderWindow> window = hvtest::makeWindow(96, 96);
  window->AddRenderer(renderer);
  vtkNew<vtkTest::ErrorObserver> errors;
  mapper->AddObserver(vtkCommand::ErrorEvent, errors);

  vtkSmartPointer<vtkImageData> vectors = makeImage(3);
  mapper->SetInputData(vectors);
  renderer->ResetCamera();
  hvtest::obliqueView(renderer, false);
  auto render = [&](vtkImageData* image, double* againstReference = nullptr)
  {
    mapper->SetInputData(image);
    errors->Clear();
    window->Render();
    vtkSmartPointer<vtkImageData> ours = hvtest::grabImage(window);
    if (againstReference)
    {
      vtkNew<vtkHybridVolumeReference> reference;
      *againstReference =
        reference->Compute(renderer, volume) ? psnr(ours, reference->GetOutput()) : 0.0;
    }
    return ours;
  };
  auto same = [](vtkImageData* a, vtkImageData* b) { return std::isinf(psnr(a, b)); };

  check(mapper->GetVectorMode() == vtkHybridVolumeMapper::DISABLED &&
      mapper->GetVectorComponent() == 0,
    "defaults: DISABLED, component 0");
  // The components themselves (three independent components: component 0's functions, the
  // others the property's defaults).
  vtkSmartPointer<vtkImageData> asComponents = render(vectors);

  // MAGNITUDE: the magnitude's pixels, and its reference.
  mapper->SetVectorMode(vtkHybridVolumeMapper::MAGNITUDE);
  double magnitudeDb = 0.0;
  vtkSmartPointer<vtkImageData> magnitude = render(vectors, &magnitudeDb);
  const bool magnitudeClean = !errors->GetError();
  mapper->SetVectorMode(vtkHybridVolumeMapper::DISABLED);
  double givenDb = 0.0;
  vtkSmartPointer<vtkImageData> given = render(makeImage(-1), &givenDb);
  std::cout << "magnitude: " << magnitudeDb << " dB against its reference (given as an array: "
            << givenDb << " dB), the components' image " << psnr(magnitude, asComponents)
            << " dB from it\n";
  check(magnitudeClean && same(magnitude, given), "MAGNITUDE: the pixels of the magnitude array");
  check(magnitudeDb >= 40.0 && magnitudeDb == givenDb,
    "MAGNITUDE: the reference is the magnitude's, >= 40 dB");
  check(psnr(magnitude, asComponents) < 30.0, "DISABLED renders the components (another image)");

  // vtkSmartVolumeMapper in its MAGNITUDE mode (the GPU mapper on the magnitude it computes):
  // the same volume, within that mapper's own departures from the model.
  {
    vtkNew<vtkSmartVolumeMapper> smart;
    smart->SetInputData(vectors);
    smart->SetVectorMode(vtkSmartVolumeMapper::MAGNITUDE);
    smart->SetAutoAdjustSampleDistances(0);
    smart->SetSampleDistance(0.25);
    volume->SetMapper(smart);
    window->Render();
    vtkSmartPointer<vtkImageData> vtkImage = hvtest::grabImage(window);
    volume->SetMapper(mapper);
    const double againstSmart = psnr(magnitude, vtkImage);
    const double componentsAgainstSmart = psnr(asComponents, vtkImage);
    std::cout << "vtkSmartVolumeMapper (MAGNITUDE) against ours: " << againstSmart
              << " dB (our DISABLED image: " << componentsAgainstSmart << " dB)\n";
    check(againstSmart >= 30.0 && againstSmart > componentsAgainstSmart + 6.0,
      "MAGNITUDE as vtkSmartVolumeMapper's");
  }

  // COMPONENT: one component alone, with component 0's functions.
  for (int c = 0; c < 3; ++c)
  {
    mapper->SetVectorMode(vtkHybridVolumeMapper::COMPONENT);
    mapper->SetVectorComponent(c);
    vtkSmartPointer<vtkImageData> one = render(vectors);
    mapper->SetVectorMode(vtkHybridVolumeMapper::DISABLED);
    vtkSmartPointer<vtkImageData> alone = render(makeImage(c));
    check(same(one, alone) && !same(one, magnitude),
      "COMPONENT " + std::to_string(c) + ": the pixels of that component alone");
  }

  // Dependent components (here 3: an error, as in DISABLED) are not reduced by COMPONENT.
  property->IndependentComponentsOff();
  mapper->SetVectorMode(vtkHybridVolumeMapper::COMPONENT);
  mapper->SetVectorComponent(1);
  render(vectors);
  const std::string dependentError = errors->GetError() ? errors->GetErrorMessage() : "";
  // MAGNITUDE applies to dependent components too (as vtkSmartVolumeMapper's).
  mapper->SetVectorMode(vtkHybridVolumeMapper::MAGNITUDE);
  vtkSmartPointer<vtkImageData> dependentMagnitude = render(vectors);
  property->IndependentComponentsOn();
  check(dependentError.find("dependent components must be 2 or 4") != std::string::npos,
    "COMPONENT leaves 3 dependent components as they are (an error)");
  check(same(dependentMagnitude, magnitude), "MAGNITUDE of dependent components");

  // A change of the data (the same array, modified) remakes the magnitude.
  vtkDataArray* values = vectors->GetPointData()->GetScalars();
  vtkSmartPointer<vtkImageData> half = makeImage(3, 0.5);
  values->DeepCopy(half->GetPointData()->GetScalars());
  values->Modified();
  vtkSmartPointer<vtkImageData> changed = render(vectors);
  mapper->SetVectorMode(vtkHybridVolumeMapper::DISABLED);
  vtkSmartPointer<vtkImageData> halfGiven = render(makeImage(-1, 0.5));
  check(same(changed, halfGiven) && !same(changed, magnitude),
    "MAGNITUDE follows a change of the data");

  // Clamped as vtkSmartVolumeMapper's settings: the mode to [DISABLED, COMPONENT], the component
  // to [0, 3], and to the scalars' last component when rendering.
  mapper->SetVectorMode(7);
  check(mapper->GetVectorMode() == vtkHybridVolumeMapper::COMPONENT, "SetVectorMode(7) clamps");
  mapper->SetVectorMode(-5);
  check(mapper->GetVectorMode() == vtkHybridVolumeMapper::DISABLED, "SetVectorMode(-5) clamps");
  mapper->SetVectorComponent(9);
  check(mapper->GetVectorComponent() == 3, "SetVectorComponent(9) clamps");
  mapper->SetVectorMode(vtkHybridVolumeMapper::COMPONENT);
  vtkSmartPointer<vtkImageData> last = render(makeImage(3));
  mapper->SetVectorMode(vtkHybridVolumeMapper::DISABLED);
  check(!errors->GetError() && same(last, render(makeImage(2))),
    "component 3 of 3 components renders the last one");

  // One component: every mode renders it as it is.
  vtkSmartPointer<vtkImageData> single = makeImage(1);
  vtkSmartPointer<vtkImageData> plain = render(single);
  mapper->SetVectorMode(vtkHybridVolumeMapper::MAGNITUDE);
  vtkSmartPointer<vtkImageData> singleMagnitude = render(single);
  mapper->SetVectorMode(vtkHybridVolumeMapper::DISABLED);
  check(same(plain, singleMagnitude), "one component: MAGNITUDE renders it as it is");
  return failures;
}
