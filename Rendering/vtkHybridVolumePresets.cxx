#include "vtkHybridVolumePresets.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderer.h"
#include "vtkVolumeProperty.h"

#include <string>

vtkStandardNewMacro(vtkHybridVolumePresets);

namespace
{
struct KnownThreshold
{
  const char* name;
  double threshold;
};

// Where material starts in each data set of ../shared/data (see its README's percentiles).
const KnownThreshold KnownThresholds[] = {
  { "aneurism", 60.0 }, // vessels are bright, everything else 0
  { "engine", 90.0 },   // the block, above the air at 0..10
  { "cthead", 70.0 },   // skin about 70-90, bone above 110
  { "mrhead", 60.0 },
  { "cranium", 300.0 }, // bone above 300 HU
  { "stent", 300.0 },
  { "teapot", 60.0 },
  { "walnut", 6000.0 },
  { "bunny", 1000.0 },
  { "tooth", 60.0 },
  { "neghip", 40.0 },
  { "bucky", 60.0 },
  { "lidc", 100.0 },
};

// The oblique view's turns, in degrees: away from every axis, so that no face of the volume is
// seen head-on.
constexpr double ObliqueAzimuth = 35.0;
constexpr double ObliqueElevation = 25.0;
}

double vtkHybridVolumePresets::GetThreshold(
  const char* dataSetName, double rangeLow, double rangeHigh)
{
  const std::string name = dataSetName ? dataSetName : "";
  for (const KnownThreshold& known : KnownThresholds)
  {
    if (name.find(known.name) != std::string::npos && known.threshold > rangeLow &&
      known.threshold < rangeHigh)
    {
      return known.threshold;
    }
  }
  return rangeLow + 0.3 * (rangeHigh - rangeLow);
}

bool vtkHybridVolumePresets::ApplyTransferFunction(vtkVolumeProperty* property,
  const char* dataSetName, double rangeLow, double rangeHigh, const char* kind)
{
  const std::string which = kind ? kind : "";
  if (!property || (which != "steep" && which != "smooth") || !(rangeHigh > rangeLow))
  {
    return false;
  }
  const double threshold = GetThreshold(dataSetName, rangeLow, rangeHigh);
  const double width = rangeHigh - rangeLow;
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(rangeLow, 0.0);
  opacity->AddPoint(threshold, 0.0);
  if (which == "steep")
  {
    opacity->AddPoint(threshold + 0.02 * width, 1.0);
    opacity->AddPoint(rangeHigh, 1.0);
  }
  else
  {
    opacity->AddPoint(threshold + 0.3 * (rangeHigh - threshold), 0.15);
    opacity->AddPoint(rangeHigh, 0.6);
  }
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(rangeLow, 0.3, 0.1, 0.05);
  color->AddRGBPoint(threshold, 0.9, 0.5, 0.3);
  color->AddRGBPoint(threshold + 0.5 * (rangeHigh - threshold), 1.0, 0.9, 0.75);
  color->AddRGBPoint(rangeHigh, 1.0, 1.0, 1.0);
  property->SetScalarOpacity(opacity);
  property->SetColor(color);
  return true;
}

void vtkHybridVolumePresets::ApplyShading(vtkVolumeProperty* property)
{
  if (!property)
  {
    return;
  }
  property->SetInterpolationTypeToLinear();
  property->ShadeOn();
  property->SetAmbient(0.2);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.3);
  property->SetSpecularPower(20.0);
}

void vtkHybridVolumePresets::ApplyObliqueView(vtkRenderer* renderer, bool parallel)
{
  if (!renderer)
  {
    return;
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetParallelProjection(parallel);
  // A known start, so that the view does not depend on where the camera was.
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(0.0, 0.0, 1.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  renderer->ResetCamera();
  camera->Azimuth(ObliqueAzimuth);
  camera->Elevation(ObliqueElevation);
  camera->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange();
}

void vtkHybridVolumePresets::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Known data sets:";
  for (const KnownThreshold& known : KnownThresholds)
  {
    os << " " << known.name << " (" << known.threshold << ")";
  }
  os << "\n";
  os << indent << "Oblique view: azimuth " << ObliqueAzimuth << ", elevation " << ObliqueElevation
     << " degrees\n";
}
