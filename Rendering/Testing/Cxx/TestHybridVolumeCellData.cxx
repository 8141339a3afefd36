// Cell scalars and array selection (issue 9). Cell data are samples at the cell centres, their
// field the trilinear interpolation between them, clamped (constant along the axis) in the outer
// half cells, over the image's point bounds: VTK's GPU mapper's definition (its cell texture spans
// the point bounds, clamp-to-edge). Checks:
// - a cell-data image whose border cells are transparent renders as the point-data image whose
//   points sit at those cell centres, and each as its reference (>= 40 dB);
// - with material in the border cells, the cell-data image agrees with its reference (>= 40 dB)
//   and with VTK's GPU mapper (which renders it from the point bounds) better than the point-data
//   image at the cell centres does (which ends half a cell in from them);
// - skipping stays lossless (bit-identical with every skip off) for cell data; pass 1 as scalar
//   slices, the preview and iso-surface blending render cell data;
// - point or cell field data selected by name and by id render the selected array (bit-identical
//   to an image holding only that array as its scalars).
#include "hvTestScenes.h"

#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkFloatArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkHybridVolumeImageCompare.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRegressionTestImage.h"
#include "vtkShortArray.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <functional>

namespace
{
using hvtest::psnr;

constexpr int Cx = 14;
constexpr int Cy = 12;
constexpr int Cz = 10;
const double Spacing[3] = { 1.0, 1.2, 0.9 };
const double Origin[3] = { -3.0, 2.0, 1.0 };

using Values = std::function<double(int, int, int)>;

/// A ball inside (whole numbers in [0, 200]), zero in the border cells.
double innerBall(int i, int j, int k)
{
  if (i == 0 || j == 0 || k == 0 || i == Cx - 1 || j == Cy - 1 || k == Cz - 1)
  {
    return 0.0;
  }
  const double x = i - 6.5;
  const double y = j - 5.5;
  const double z = k - 4.5;
  return std::round(200.0 * std::exp(-(x * x + y * y + z * z) / 14.0));
}

/// Material up to the border: a slab across the whole box and a ball at a corner.
double toTheBorder(int i, int j, int k)
{
  const double slab = std::abs(i - 0.4 * j - 4.0) < 2.5 ? 120.0 : 30.0;
  const double x = i - (Cx - 1.0);
  const double y = j - (Cy - 1.0);
  const double z = k;
  return std::round(std::max(slab, 200.0 * std::exp(-(x * x + y * y + z * z) / 10.0)));
}

vtkSmartPointer<vtkDataArray> makeArray(const char* name, const Values& values, bool shorts = false)
{
  vtkSmartPointer<vtkDataArray> array = shorts
    ? vtkSmartPointer<vtkDataArray>(vtkSmartPointer<vtkShortArray>::New())
    : vtkSmartPointer<vtkDataArray>(vtkSmartPointer<vtkUnsignedCharArray>::New());
  array->SetName(name);
  array->SetNumberOfTuples(static_cast<vtkIdType>(Cx) * Cy * Cz);
  for (int k = 0; k < Cz; ++k)
    for (int j = 0; j < Cy; ++j)
      for (int i = 0; i < Cx; ++i)
      {
        array->SetTuple1(i + Cx * (j + Cy * k), values(i, j, k));
      }
  return array;
}

/// The cells' image: (Cx + 1) x (Cy + 1) x (Cz + 1) points, the values as cell scalars.
vtkSmartPointer<vtkImageData> cellImage(const Values& values)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(Cx + 1, Cy + 1, Cz + 1);
  image->SetSpacing(Spacing[0], Spacing[1], Spacing[2]);
  image->SetOrigin(Origin[0], Origin[1], Origin[2]);
  image->GetCellData()->SetScalars(makeArray("cells", values));
  return image;
}

/// The same values as point scalars at the cell centres.
vtkSmartPointer<vtkImageData> centreImage(const Values& values)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(Cx, Cy, Cz);
  image->SetSpacing(Spacing[0], Spacing[1], Spacing[2]);
  image->SetOrigin(
    Origin[0] + 0.5 * Spacing[0], Origin[1] + 0.5 * Spacing[1], Origin[2] + 0.5 * Spacing[2]);
  image->GetPointData()->SetScalars(makeArray("points", values));
  return image;
}

void setTransferFunctions(vtkVolumeProperty* property)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.0, 0.2, 0.3, 1.0);
  color->AddRGBPoint(100.0, 1.0, 0.5, 0.2);
  color->AddRGBPoint(200.0, 1.0, 1.0, 0.8);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(20.0, 0.0);
  opacity->AddPoint(120.0, 0.3);
  opacity->AddPoint(200.0, 0.7);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(1.5);
  property->ShadeOn();
  property->SetInterpolationTypeToLinear();
}

bool sameBits(vtkFloatArray* a, vtkFloatArray* b)
{
  return a->GetNumberOfValues() > 0 && a->GetNumberOfValues() == b->GetNumberOfValues() &&
    std::memcmp(a->GetPointer(0), b->GetPointer(0),
      sizeof(float) * static_cast<std::size_t>(a->GetNumberOfValues())) == 0;
}
}

int TestHybridVolumeCellData(int argc, char* argv[])
{
  int failures = 0;
  vtkNew<vtkHybridVolumeMapper> mapper;
  vtkNew<vtkVolumeProperty> property;
  setTransferFunctions(property);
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

  struct Frame
  {
    vtkSmartPointer<vtkImageData> pixels;
    vtkSmartPointer<vtkImageData> reference;
    vtkNew<vtkFloatArray> image;
    std::string error;
  };
  auto render = [&](vtkImageData* image, Frame& out)
  {
    errors->Clear();
    mapper->SetInputData(image);
    window->Render();
    out.error = errors->GetError() ? errors->GetErrorMessage() : "";
    out.pixels = hvtest::grabImage(window);
    mapper->GetLastImage(out.image);
    vtkNew<vtkHybridVolumeReference> reference;
    if (reference->Compute(renderer, volume))
    {
      out.reference = reference->GetOutput();
    }
    else
    {
      out.error += " (no reference)";
    }
  };

  // One camera for all: the cell image's bounds (the point image's are half a cell smaller).
  vtkSmartPointer<vtkImageData> inner = cellImage(innerBall);
  mapper->SetInputData(inner);
  renderer->ResetCamera();
  hvtest::obliqueView(renderer, false);

  // 1. Transparent border cells: the cell image renders as the point image at the cell centres.
  {
    Frame cells;
    Frame points;
    render(inner, cells);
    render(centreImage(innerBall), points);
    const bool ok = cells.error.empty() && points.error.empty();
    const double cellsVsReference = ok ? psnr(cells.pixels, cells.reference) : 0.0;
    const double pointsVsReference = ok ? psnr(points.pixels, points.reference) : 0.0;
    const double cellsVsPoints = ok ? psnr(cells.pixels, points.pixels) : 0.0;
    const double references = ok ? psnr(cells.reference, points.reference) : 0.0;
    std::cout << "transparent border: cells " << cellsVsReference << " dB, points "
              << pointsVsReference << " dB against their references; cells against points "
              << cellsVsPoints << " dB, their references " << references << " dB\n";
    // The two differ only in where the sample lattice starts (the cells' box is half a cell
    // larger): the references agree to the reference's own convergence, the renders to a
    // fraction of their error against it.
    if (!ok || cellsVsReference < 40.0 || pointsVsReference < 40.0 || cellsVsPoints < 45.0 ||
      references < 55.0)
    {
      std::cerr << "  the cell image did not render as the point image " << cells.error
                << points.error << "\n";
      ++failures;
    }
  }

  // 2. Material up to the border: the clamped outer half cells are part of the volume.
  vtkSmartPointer<vtkImageData> full = cellImage(toTheBorder);
  Frame cells;
  Frame points;
  render(full, cells);
  render(centreImage(toTheBorder), points);
  {
    const double cellsVsReference = cells.error.empty() ? psnr(cells.pixels, cells.reference) : 0.0;
    // VTK's GPU mapper, without jittering, a fine step, unshaded (its gradients and lights are
    // its own), against ours unshaded, for the cell image and the point image at the centres.
    property->ShadeOff();
    Frame flatCells;
    Frame flatPoints;
    render(full, flatCells);
    render(centreImage(toTheBorder), flatPoints);
    vtkNew<vtkGPUVolumeRayCastMapper> gpu;
    gpu->SetInputData(full);
    gpu->SetAutoAdjustSampleDistances(0);
    gpu->SetLockSampleDistanceToInputSpacing(0);
    gpu->SetSampleDistance(0.1);
    gpu->SetUseJittering(0);
    volume->SetMapper(gpu);
    window->Render();
    vtkSmartPointer<vtkImageData> vtkImage = hvtest::grabImage(window);
    volume->SetMapper(mapper);
    property->ShadeOn();
    const double cellsVsGpu = psnr(flatCells.pixels, vtkImage);
    const double pointsVsGpu = psnr(flatPoints.pixels, vtkImage);
    const double referenceVsGpu = psnr(flatCells.reference, vtkImage);
    std::cout << "material at the border: cells " << cellsVsReference
              << " dB against the reference; unshaded, VTK's GPU mapper against ours " << cellsVsGpu
              << " dB, against the reference " << referenceVsGpu
              << " dB, against the point image at the cell centres " << pointsVsGpu << " dB\n";
    // Unshaded with a fine step, the GPU mapper's departures from the model (its opacity
    // correction and 8-bit tables) keep it some 50 dB from our image; the rim half a cell wide
    // that the point image lacks costs far more (about 25 dB).
    if (!cells.error.empty() || !flatCells.error.empty() || cellsVsReference < 40.0 ||
      cellsVsGpu < 40.0 || !(cellsVsGpu > pointsVsGpu + 10.0))
    {
      std::cerr << "  the cell data did not render as the model and VTK's GPU mapper define it "
                << cells.error << "\n";
      ++failures;
    }
  }

  // 3. Lossless skipping, the scalar slices, the preview and iso-surfaces with cell data.
  {
    mapper->SetInputData(full);
    hvtest::BoundedAndFull frames;
    hvtest::renderBoundedAndFull(window, mapper, frames);
    errors->Clear();
    mapper->SetPassOneModeToScalarSlices();
    window->Render();
    const double slices = psnr(hvtest::grabImage(window), cells.reference);
    mapper->SetPassOneModeToBrickFaces();
    mapper->SetInteractiveMode(vtkHybridVolumeMapper::INTERACTIVE_ALWAYS_PREVIEW);
    window->Render();
    const std::size_t preview = hvtest::coveredPixels(hvtest::readPixels(window), background);
    mapper->SetInteractiveMode(vtkHybridVolumeMapper::INTERACTIVE_AUTO);
    property->GetIsoSurfaceValues()->SetValue(0, 100.0);
    mapper->SetBlendModeToIsoSurface();
    window->Render();
    const std::size_t iso = hvtest::coveredPixels(hvtest::readPixels(window), background);
    hvtest::BoundedAndFull isoFrames;
    hvtest::renderBoundedAndFull(window, mapper, isoFrames);
    mapper->SetBlendModeToComposite();
    std::cout << "cell data: skipping " << (frames.identical() ? "lossless" : "NOT LOSSLESS")
              << " (iso " << (isoFrames.identical() ? "lossless" : "NOT LOSSLESS")
              << "); scalar slices " << slices << " dB against the reference; preview " << preview
              << " pixels, iso-surface " << iso << " pixels covered\n";
    if (errors->GetError() || !frames.identical() || !isoFrames.identical() || slices < 40.0 ||
      preview < 1000 || iso < 1000)
    {
      std::cerr << "  " << (errors->GetError() ? errors->GetErrorMessage() : "") << "\n";
      ++failures;
    }
  }

  // 4. Too few cells: an error, nothing drawn.
  {
    auto thin = vtkSmartPointer<vtkImageData>::New();
    thin->SetDimensions(6, 6, 2);
    vtkNew<vtkUnsignedCharArray> values;
    values->SetNumberOfTuples(25);
    values->FillValue(100);
    thin->GetCellData()->SetScalars(values);
    errors->Clear();
    mapper->SetInputData(thin);
    window->Render();
    const std::string message = errors->GetError() ? errors->GetErrorMessage() : "";
    std::cout << "one cell thick: " << message << "\n";
    if (message.find("at least 2 along each axis") == std::string::npos ||
      hvtest::coveredPixels(hvtest::readPixels(window), background) != 0)
    {
      ++failures;
    }
  }

  // 5. Array selection: two arrays of point field data and two of cell field data, each picked
  // by name and by id, against an image holding only that array as its scalars.
  {
    auto many = vtkSmartPointer<vtkImageData>::New();
    many->SetDimensions(Cx, Cy, Cz);
    many->SetSpacing(Spacing[0], Spacing[1], Spacing[2]);
    many->SetOrigin(
      Origin[0] + 0.5 * Spacing[0], Origin[1] + 0.5 * Spacing[1], Origin[2] + 0.5 * Spacing[2]);
    many->GetPointData()->AddArray(makeArray("ball", innerBall));
    many->GetPointData()->AddArray(makeArray("slab", toTheBorder, true));
    auto manyCells = vtkSmartPointer<vtkImageData>::New();
    manyCells->SetDimensions(Cx + 1, Cy + 1, Cz + 1);
    manyCells->SetSpacing(Spacing[0], Spacing[1], Spacing[2]);
    manyCells->SetOrigin(Origin[0], Origin[1], Origin[2]);
    manyCells->GetCellData()->AddArray(makeArray("slab", toTheBorder, true));
    manyCells->GetCellData()->AddArray(makeArray("ball", innerBall));

    Frame expected[4]; // ball points, slab points, ball cells, slab cells
    render(centreImage(innerBall), expected[0]);
    {
      vtkSmartPointer<vtkImageData> slab = centreImage(toTheBorder);
      slab->GetPointData()->SetScalars(makeArray("slab", toTheBorder, true));
      render(slab, expected[1]);
    }
    render(inner, expected[2]);
    {
      vtkSmartPointer<vtkImageData> slab = cellImage(toTheBorder);
      slab->GetCellData()->SetScalars(makeArray("slab", toTheBorder, true));
      render(slab, expected[3]);
    }
    const struct
    {
      const char* what;
      bool cells;
      const char* name; // null: by id
      int id;
      int expected;
    } selections[] = { { "point field 'slab' by name", false, "slab", -1, 1 },
      { "point field 'ball' by name", false, "ball", -1, 0 },
      { "point field 1 (slab) by id", false, nullptr, 1, 1 },
      { "point field 0 (ball) by id", false, nullptr, 0, 0 },
      { "cell field 'ball' by name", true, "ball", -1, 2 },
      { "cell field 0 (slab) by id", true, nullptr, 0, 3 },
      { "cell field 1 (ball) by id", true, nullptr, 1, 2 } };
    for (const auto& s : selections)
    {
      if (s.cells)
      {
        mapper->SetScalarModeToUseCellFieldData();
      }
      else
      {
        mapper->SetScalarModeToUsePointFieldData();
      }
      if (s.name)
      {
        mapper->SelectScalarArray(s.name);
      }
      else
      {
        mapper->SelectScalarArray(s.id);
      }
      Frame f;
      render(s.cells ? manyCells : many, f);
      const bool same = sameBits(f.image, expected[s.expected].image);
      std::cout << s.what << ": " << (same ? "the selected array" : "NOT the selected array") << " "
                << f.error << "\n";
      if (!f.error.empty() || !same)
      {
        ++failures;
      }
    }
    // Cell data through SetScalarModeToUseCellData (the cell scalars).
    mapper->SetScalarModeToUseCellData();
    Frame f;
    render(full, f);
    if (!f.error.empty() || !sameBits(f.image, cells.image))
    {
      std::cerr << "SetScalarModeToUseCellData did not render the cell scalars " << f.error << "\n";
      ++failures;
    }
    mapper->SetScalarModeToDefault();
  }

  // The baseline: the cell data with material up to the border.
  mapper->SetInputData(full);
  window->Render();
  const int result = vtkRegressionTestImage(window);
  (void)argc;
  (void)argv;
  return (failures == 0 && result != vtkTesting::FAILED) ? EXIT_SUCCESS : EXIT_FAILURE;
}
