// Every numeric type of a vtkImageData renders (issue 9, scalar types): one field of whole numbers
// in [0, 120], which every type holds exactly, stored as each type renders bit-identically to the
// unsigned char one (the ray caster reads every type as float), each agrees with its own reference
// image (>= 40 dB) and the references of all types are the same image. The signed types also
// render the field shifted to [-60, 60] (transfer functions shifted alike), double data with
// fractional values, NaN and infinities renders as its reference and as the same float data does,
// and double data beyond float's range is an error. Pass 1 as scalar slices and the interaction
// preview upload every type as a texture: both render each type, one after the other. Skipping
// stays lossless (bit-identical with every skip off) for every type.
#include "hvTestScenes.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkHybridVolumeImageCompare.h"
#include "vtkPiecewiseFunction.h"
#include "vtkTestErrorObserver.h"

#include <cmath>
#include <limits>

namespace
{
constexpr int Nx = 22;
constexpr int Ny = 20;
constexpr int Nz = 18;

/// The field's value at voxel (i, j, k): a ball and a slanted slab, whole numbers in [0, 120].
double fieldValue(int i, int j, int k)
{
  const double x = i - 10.0;
  const double y = j - 9.0;
  const double z = k - 8.5;
  const double ball = 120.0 * std::exp(-(x * x + y * y + z * z) / 40.0);
  const double slab = std::abs(x + 0.5 * y - 0.3 * z - 6.0) < 2.0 ? 70.0 : 0.0;
  return std::round(std::max(ball, slab));
}

vtkSmartPointer<vtkImageData> makeImage(int vtkType, double shift, double scale = 1.0)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(Nx, Ny, Nz);
  image->SetSpacing(1.0, 1.1, 0.9);
  vtkSmartPointer<vtkDataArray> scalars =
    vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(vtkType));
  scalars->SetName("values");
  scalars->SetNumberOfTuples(static_cast<vtkIdType>(Nx) * Ny * Nz);
  for (int k = 0; k < Nz; ++k)
    for (int j = 0; j < Ny; ++j)
      for (int i = 0; i < Nx; ++i)
      {
        scalars->SetTuple1(i + Nx * (j + Ny * k), scale * fieldValue(i, j, k) + shift);
      }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

/// Transfer functions over [0, 120] (shifted by `shift`, scaled by `scale`), shaded.
void setTransferFunctions(vtkVolumeProperty* property, double shift, double scale = 1.0)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(shift, 0.1, 0.2, 0.9);
  color->AddRGBPoint(shift + 60.0 * scale, 0.9, 0.6, 0.2);
  color->AddRGBPoint(shift + 120.0 * scale, 1.0, 1.0, 0.9);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(shift, 0.0);
  opacity->AddPoint(shift + 25.0 * scale, 0.0);
  opacity->AddPoint(shift + 70.0 * scale, 0.25);
  opacity->AddPoint(shift + 120.0 * scale, 0.8);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(2.0);
  property->ShadeOn();
  property->SetAmbient(0.2);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.3);
  property->SetSpecularPower(12.0);
  property->SetInterpolationTypeToLinear();
}

struct Rendered
{
  vtkNew<vtkFloatArray> image; // the mapper's own float image
  vtkSmartPointer<vtkImageData> pixels;
  vtkSmartPointer<vtkImageData> reference;
  double psnr = 0.0;
  std::string error;
};

bool sameBits(vtkFloatArray* a, vtkFloatArray* b)
{
  return a->GetNumberOfValues() > 0 && a->GetNumberOfValues() == b->GetNumberOfValues() &&
    std::memcmp(a->GetPointer(0), b->GetPointer(0),
      sizeof(float) * static_cast<std::size_t>(a->GetNumberOfValues())) == 0;
}

bool sameImage(vtkImageData* a, vtkImageData* b)
{
  vtkNew<vtkHybridVolumeImageCompare> compare;
  hvtest::compare(a, b, compare);
  return compare->GetMaximumDifference() == 0.0;
}
}

int TestHybridVolumeScalarTypes(int, char*[])
{
  int failures = 0;
  vtkNew<vtkHybridVolumeMapper> mapper;
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(0.1, 0.1, 0.2);
  vtkSmartPointer<vtkRenderWindow> window = hvtest::makeWindow(80, 80);
  window->AddRenderer(renderer);
  vtkNew<vtkTest::ErrorObserver> errors;
  mapper->AddObserver(vtkCommand::ErrorEvent, errors);
  mapper->AddObserver(vtkCommand::WarningEvent, errors);

  // Renders `image` (leaves it as the input) and its reference.
  auto render = [&](vtkImageData* image, Rendered& out)
  {
    errors->Clear();
    mapper->SetInputData(image);
    window->Render();
    out.error = errors->GetError() ? errors->GetErrorMessage() : "";
    mapper->GetLastImage(out.image);
    out.pixels = hvtest::grabImage(window);
    vtkNew<vtkHybridVolumeReference> reference;
    if (!reference->Compute(renderer, volume))
    {
      out.error += " (no reference)";
      return;
    }
    out.reference = reference->GetOutput();
    vtkNew<vtkHybridVolumeImageCompare> compare;
    hvtest::compare(out.pixels, out.reference, compare);
    out.psnr = compare->GetPSNR();
  };

  setTransferFunctions(property, 0.0);
  vtkSmartPointer<vtkImageData> first = makeImage(VTK_UNSIGNED_CHAR, 0.0);
  mapper->SetInputData(first);
  renderer->ResetCamera();
  hvtest::obliqueView(renderer, false);

  Rendered base;
  render(first, base);
  const int background[3] = { 26, 26, 51 };
  const std::size_t covered = hvtest::coveredPixels(hvtest::readPixels(window), background);
  std::cout << "unsigned char: " << base.psnr << " dB against the reference, " << covered
            << " pixels covered\n";
  if (!base.error.empty() || base.psnr < 40.0 || covered < 1500)
  {
    std::cerr << "the unsigned char field did not render as its reference " << base.error << "\n";
    return EXIT_FAILURE;
  }

  const struct
  {
    int type;
    bool isSigned;
  } types[] = { { VTK_SIGNED_CHAR, true }, { VTK_CHAR, std::numeric_limits<char>::is_signed },
    { VTK_SHORT, true }, { VTK_UNSIGNED_SHORT, false }, { VTK_INT, true },
    { VTK_UNSIGNED_INT, false }, { VTK_LONG, true }, { VTK_UNSIGNED_LONG, false },
    { VTK_LONG_LONG, true }, { VTK_UNSIGNED_LONG_LONG, false }, { VTK_ID_TYPE, true },
    { VTK_FLOAT, true }, { VTK_DOUBLE, true } };
  for (const auto& t : types)
  {
    vtkSmartPointer<vtkImageData> image = makeImage(t.type, 0.0);
    const char* name = image->GetPointData()->GetScalars()->GetDataTypeAsString();
    Rendered r;
    render(image, r);
    const bool identical = sameBits(r.image, base.image);
    const bool sameReference = r.reference && sameImage(r.reference, base.reference);
    std::cout << name << ": " << r.psnr << " dB against its reference, "
              << (identical ? "bit-identical to" : "DIFFERENT from") << " unsigned char, reference "
              << (sameReference ? "identical" : "DIFFERENT") << "\n";
    // Skipping stays lossless for every type: every skip off gives the same bits.
    hvtest::BoundedAndFull frames;
    hvtest::renderBoundedAndFull(window, mapper, frames);
    if (!r.error.empty() || r.psnr < 40.0 || !identical || !sameReference || !frames.identical())
    {
      std::cerr << "  " << name << " failed " << r.error << "\n";
      ++failures;
    }
    if (t.isSigned)
    {
      // Negative values: the field shifted to [-60, 60], the functions with it.
      setTransferFunctions(property, -60.0);
      vtkSmartPointer<vtkImageData> shifted = makeImage(t.type, -60.0);
      Rendered s;
      render(shifted, s);
      vtkNew<vtkHybridVolumeImageCompare> compare;
      hvtest::compare(s.pixels, base.pixels, compare);
      std::cout << "  shifted to [-60, 60]: " << s.psnr << " dB against its reference, "
                << compare->GetPSNR() << " dB against the unshifted image\n";
      if (!s.error.empty() || s.psnr < 40.0 || compare->GetPSNR() < 40.0)
      {
        std::cerr << "  " << name << " shifted failed " << s.error << "\n";
        ++failures;
      }
      setTransferFunctions(property, 0.0);
      mapper->SetInputData(image);
    }
    // Pass 1 as scalar slices and the preview upload the scalars as a texture.
    mapper->SetPassOneModeToScalarSlices();
    errors->Clear();
    window->Render();
    vtkNew<vtkHybridVolumeImageCompare> slices;
    hvtest::compare(hvtest::grabImage(window), r.reference, slices);
    mapper->SetPassOneModeToBrickFaces();
    mapper->SetInteractiveMode(vtkHybridVolumeMapper::INTERACTIVE_ALWAYS_PREVIEW);
    window->Render();
    const std::size_t previewCovered =
      hvtest::coveredPixels(hvtest::readPixels(window), background);
    mapper->SetInteractiveMode(vtkHybridVolumeMapper::INTERACTIVE_AUTO);
    std::cout << "  scalar slices: " << slices->GetPSNR() << " dB against the reference; preview "
              << previewCovered << " pixels covered, preview frame "
              << (mapper->GetLastFrameWasPreview() ? "yes" : "no") << "\n";
    if (errors->GetError() || slices->GetPSNR() < 40.0 || previewCovered < 1000 ||
      !mapper->GetLastFrameWasPreview())
    {
      std::cerr << "  " << name << ": the scalar slices or the preview failed "
                << (errors->GetError() ? errors->GetErrorMessage() : "") << "\n";
      ++failures;
    }
  }

  // Double data with fractional values, NaN and infinities, and the same values as float (the
  // fractions chosen so that float holds them exactly: the ray caster reads both alike).
  for (double scale : { 0.001, 1e20 })
  {
    setTransferFunctions(property, 0.0, scale);
    vtkSmartPointer<vtkImageData> doubles = makeImage(VTK_DOUBLE, 0.0, scale);
    vtkSmartPointer<vtkImageData> floats = makeImage(VTK_FLOAT, 0.0, scale);
    vtkDataArray* d = doubles->GetPointData()->GetScalars();
    vtkDataArray* f = floats->GetPointData()->GetScalars();
    const double special[3] = { std::numeric_limits<double>::quiet_NaN(),
      std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity() };
    for (vtkIdType n = 0; n < d->GetNumberOfTuples(); ++n)
    {
      const double v = static_cast<double>(static_cast<float>(d->GetTuple1(n) * 0.875));
      const double value = n % 97 == 5 ? special[(n / 97) % 3] : v;
      d->SetTuple1(n, value);
      f->SetTuple1(n, value);
    }
    Rendered rd;
    render(doubles, rd);
    const std::string warning = errors->GetWarning() ? errors->GetWarningMessage() : "";
    Rendered rf;
    render(floats, rf);
    const bool identical = sameBits(rd.image, rf.image);
    std::cout << "double with NaN and infinities, scale " << scale << ": " << rd.psnr
              << " dB against its reference, "
              << (identical ? "bit-identical to" : "DIFFERENT from")
              << " float; warning: " << warning << "\n";
    if (!rd.error.empty() || rd.psnr < 40.0 || !identical ||
      warning.find("non-finite") == std::string::npos)
    {
      std::cerr << "  the double data with NaN failed " << rd.error << "\n";
      ++failures;
    }
  }
  setTransferFunctions(property, 0.0);

  // Doubles beyond float's range: an error, nothing drawn.
  vtkSmartPointer<vtkImageData> huge = makeImage(VTK_DOUBLE, 0.0, 1e300);
  errors->Clear();
  mapper->SetInputData(huge);
  window->Render();
  const std::string message = errors->GetError() ? errors->GetErrorMessage() : "";
  const std::size_t hugeCovered = hvtest::coveredPixels(hvtest::readPixels(window), background);
  std::cout << "double beyond float: " << message << "\n";
  if (message.find("beyond the range of float") == std::string::npos || hugeCovered != 0)
  {
    std::cerr << "  doubles beyond float's range were not refused\n";
    ++failures;
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
