// Each bad input is reported through vtkErrorMacro with a message naming the problem, nothing is
// drawn, nothing crashes, and the next valid frame renders normally.
#include "hvTestScenes.h"

#include "vtkBitArray.h"
#include "vtkFloatArray.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkTestErrorObserver.h"
#include "vtkUnsignedCharArray.h"

namespace
{
vtkSmartPointer<vtkImageData> makeImage(int nx, int ny, int nz, vtkDataArray* scalars)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, ny, nz);
  if (scalars)
  {
    const vtkIdType n = static_cast<vtkIdType>(nx) * ny * nz;
    scalars->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      for (int c = 0; c < scalars->GetNumberOfComponents(); ++c)
      {
        scalars->SetComponent(i, c, (i % 7) * 30.0);
      }
    }
    scalars->SetName("scalars");
    image->GetPointData()->SetScalars(scalars);
  }
  return image;
}

/// A valid 16^3 ball of unsigned char.
vtkSmartPointer<vtkImageData> makeBall()
{
  vtkNew<vtkUnsignedCharArray> scalars;
  auto image = makeImage(16, 16, 16, scalars);
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 16; ++i)
      {
        const double r2 = (i - 7.5) * (i - 7.5) + (j - 7.5) * (j - 7.5) + (k - 7.5) * (k - 7.5);
        scalars->SetValue(i + 16 * (j + 16 * k), r2 < 36.0 ? 200 : 0);
      }
  return image;
}
}

int TestHybridVolumeBadInput(int, char*[])
{
  int failures = 0;
  vtkNew<vtkHybridVolumeMapper> mapper;
  vtkNew<vtkVolumeProperty> property;
  vtkHybridVolumePresets::ApplyTransferFunction(property, "ball", 0.0, 255.0, "steep");
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkSmartPointer<vtkRenderWindow> window = hvtest::makeWindow(64, 64);
  window->AddRenderer(renderer);
  const int black[3] = { 0, 0, 0 };

  vtkNew<vtkTest::ErrorObserver> errors;
  mapper->AddObserver(vtkCommand::ErrorEvent, errors);

  // A valid frame, so that the camera sees the ball's bounds and later frames can be compared.
  vtkSmartPointer<vtkImageData> ball = makeBall();
  mapper->SetInputData(ball);
  renderer->ResetCamera();
  window->Render();
  if (errors->GetError() || hvtest::coveredPixels(hvtest::readPixels(window), black) == 0)
  {
    std::cerr << "the valid ball did not render\n";
    return EXIT_FAILURE;
  }

  struct Case
  {
    const char* name;
    vtkSmartPointer<vtkImageData> image; // null: no input at all
    const char* expected;                // words the error message must contain
  };
  vtkNew<vtkUnsignedCharArray> fiveComponents;
  fiveComponents->SetNumberOfComponents(5);
  vtkNew<vtkBitArray> bits;
  vtkNew<vtkUnsignedCharArray> flat;
  auto empty = vtkSmartPointer<vtkImageData>::New();
  empty->SetExtent(0, -1, 0, -1, 0, -1);
  const Case cases[] = {
    { "no input", nullptr, "no input" },
    { "no scalars", makeImage(8, 8, 8, nullptr), "no scalars" },
    { "empty extent", empty, "empty extent" },
    { "one slice", makeImage(8, 8, 1, flat), "at least 2" },
    { "five components", makeImage(8, 8, 8, fiveComponents), "5 components" },
    { "bit scalars", makeImage(8, 8, 8, bits), "type bit" },
  };
  for (const Case& c : cases)
  {
    errors->Clear();
    if (c.image)
    {
      mapper->SetInputData(c.image);
      window->Render();
    }
    else
    {
      // vtkVolume skips a mapper without input (the pipeline reports it); a caller that renders
      // the mapper directly gets the mapper's own error.
      mapper->RemoveAllInputConnections(0);
      window->Render();
      mapper->Render(renderer, volume);
    }
    const std::string message = errors->GetError() ? errors->GetErrorMessage() : "";
    const std::size_t covered = hvtest::coveredPixels(hvtest::readPixels(window), black);
    std::cout << c.name << ": " << (message.empty() ? "(no error)" : message) << "\n";
    if (message.find(c.expected) == std::string::npos)
    {
      std::cerr << "  expected an error mentioning '" << c.expected << "'\n";
      ++failures;
    }
    if (covered != 0)
    {
      std::cerr << "  " << covered << " pixels were drawn for a bad input\n";
      ++failures;
    }
  }

  // Unsupported settings are errors too, not silently ignored.
  mapper->SetInputData(ball);
  const struct
  {
    const char* name;
    const char* expected;
  } settings[] = { { "blend mode", "SLICE_BLEND" },
    { "iso-surface without values", "needs at least one iso value" },
    { "clipping plane with a zero normal", "clipping plane 0" },
    { "non-finite cropping planes", "cropping region planes are not finite" } };
  for (const auto& s : settings)
  {
    errors->Clear();
    if (std::string(s.name) == "blend mode")
    {
      mapper->SetBlendModeToSlice();
    }
    else if (std::string(s.name) == "iso-surface without values")
    {
      mapper->SetBlendModeToIsoSurface();
      volume->GetProperty()->GetIsoSurfaceValues()->SetNumberOfContours(0);
    }
    else if (std::string(s.name) == "clipping plane with a zero normal")
    {
      mapper->SetBlendModeToComposite();
      vtkNew<vtkPlane> plane;
      plane->SetNormal(0.0, 0.0, 0.0);
      mapper->AddClippingPlane(plane);
    }
    else
    {
      mapper->RemoveAllClippingPlanes();
      mapper->CroppingOn();
      mapper->SetCroppingRegionPlanes(0.0, std::nan(""), 0.0, 1.0, 0.0, 1.0);
    }
    window->Render();
    const std::string message = errors->GetError() ? errors->GetErrorMessage() : "";
    std::cout << s.name << ": " << message << "\n";
    if (message.find(s.expected) == std::string::npos)
    {
      std::cerr << "  expected an error mentioning '" << s.expected << "'\n";
      ++failures;
    }
  }
  mapper->CroppingOff();

  // A renderer without a render window: an error, no crash.
  errors->Clear();
  vtkNew<vtkRenderer> orphan;
  mapper->Render(orphan, volume);
  if (!errors->GetError() ||
    std::string(errors->GetErrorMessage()).find("no render window") == std::string::npos)
  {
    std::cerr << "a renderer without a window was not reported\n";
    ++failures;
  }

  // The next valid frame renders normally.
  errors->Clear();
  window->Render();
  const std::size_t covered = hvtest::coveredPixels(hvtest::readPixels(window), black);
  if (errors->GetError() || covered == 0 || mapper->GetLastRaysCast() == 0)
  {
    std::cerr << "the valid frame after the bad inputs did not render (" << covered
              << " pixels covered)\n";
    ++failures;
  }

  // A property with a gray transfer function only (VTK's default colour) renders in gray.
  vtkNew<vtkVolumeProperty> grayProperty;
  grayProperty->SetScalarOpacity(property->GetScalarOpacity());
  vtkNew<vtkPiecewiseFunction> gray;
  gray->AddPoint(0.0, 0.0);
  gray->AddPoint(255.0, 1.0);
  grayProperty->SetColor(gray);
  volume->SetProperty(grayProperty);
  errors->Clear();
  window->Render();
  const std::vector<unsigned char> grayPixels = hvtest::readPixels(window);
  bool allGray = true;
  for (std::size_t i = 0; i + 2 < grayPixels.size(); i += 3)
  {
    allGray = allGray && grayPixels[i] == grayPixels[i + 1] && grayPixels[i] == grayPixels[i + 2];
  }
  if (errors->GetError() || hvtest::coveredPixels(grayPixels, black) == 0 || !allGray)
  {
    std::cerr << "a gray transfer function did not render in gray\n";
    ++failures;
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
