#include "vtkHybridVolumeReference.h"

#include "vtkHybridVolumeScene.h"

#include "hvReference.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <chrono>
#include <string>

vtkStandardNewMacro(vtkHybridVolumeReference);

namespace
{
/// The nodes of `f` as a piecewise-linear function; false where a node bends the segment.
bool nodesOf(vtkPiecewiseFunction* f, hv::PiecewiseLinear& out)
{
  out = hv::PiecewiseLinear();
  out.clamp = f->GetClamping() != 0;
  for (int i = 0; i < f->GetSize(); ++i)
  {
    double node[4];
    f->GetNodeValue(i, node);
    if (node[2] != 0.5 || node[3] != 0.0)
    {
      return false;
    }
    out.x.push_back(node[0]);
    out.y.push_back(node[1]);
  }
  return true;
}

/// The gradient opacity of `component` as nodes, and whether one applies; false where its nodes
/// bend their segments (a constant, which no midpoint bends, is always exact).
bool gradientOpacityNodes(
  vtkVolumeProperty* property, int component, hv::PiecewiseLinear& out, bool& used)
{
  used = false;
  vtkPiecewiseFunction* gradientOpacity = hvvtk::gradientOpacityOf(property, component);
  if (!gradientOpacity)
  {
    return true;
  }
  used = true;
  double constant = 1.0;
  if (hvvtk::isConstantFunction(gradientOpacity, constant))
  {
    out.x = { 0.0 };
    out.y = { constant };
    out.clamp = true;
    return true;
  }
  return nodesOf(gradientOpacity, out);
}

bool nodesOf(vtkVolumeProperty* property, hv::PiecewiseLinear rgb[3], int component = 0)
{
  if (property->GetColorChannels(component) == 1)
  {
    const bool ok = nodesOf(property->GetGrayTransferFunction(component), rgb[0]);
    rgb[1] = rgb[2] = rgb[0];
    return ok;
  }
  vtkColorTransferFunction* f = property->GetRGBTransferFunction(component);
  if (f->GetColorSpace() != VTK_CTF_RGB)
  {
    return false;
  }
  for (int c = 0; c < 3; ++c)
  {
    rgb[c] = hv::PiecewiseLinear();
    rgb[c].clamp = f->GetClamping() != 0;
  }
  for (int i = 0; i < f->GetSize(); ++i)
  {
    double node[6];
    f->GetNodeValue(i, node);
    if (node[4] != 0.5 || node[5] != 0.0)
    {
      return false;
    }
    for (int c = 0; c < 3; ++c)
    {
      rgb[c].x.push_back(node[0]);
      rgb[c].y.push_back(node[1 + c]);
    }
  }
  return true;
}
}

//------------------------------------------------------------------------------
vtkHybridVolumeReference::vtkHybridVolumeReference()
  : Output(vtkSmartPointer<vtkImageData>::New())
{
}

//------------------------------------------------------------------------------
vtkHybridVolumeReference::~vtkHybridVolumeReference() = default;

//------------------------------------------------------------------------------
vtkImageData* vtkHybridVolumeReference::GetOutput()
{
  return this->Output;
}

//------------------------------------------------------------------------------
bool vtkHybridVolumeReference::Compute(vtkRenderer* renderer, vtkVolume* volume)
{
  const auto start = std::chrono::steady_clock::now();
  if (!renderer || !renderer->GetRenderWindow())
  {
    vtkErrorMacro(<< "Cannot compute the reference: the renderer is not in a render window.");
    return false;
  }
  auto* mapper = volume ? vtkVolumeMapper::SafeDownCast(volume->GetMapper()) : nullptr;
  if (!mapper)
  {
    vtkErrorMacro(<< "Cannot compute the reference: the volume has no vtkVolumeMapper.");
    return false;
  }
  vtkImageData* image = nullptr;
  vtkDataArray* scalars = nullptr;
  hvvtk::DerivedScalars vectorScalars; // a vtkHybridVolumeMapper's VectorMode
  std::string problem =
    hvvtk::findInputProblem(mapper, volume, false, image, scalars, vectorScalars);
  if (problem.empty() && scalars->GetNumberOfComponents() > 1 &&
    mapper->GetBlendMode() != vtkVolumeMapper::COMPOSITE_BLEND)
  {
    // (The mapper renders dependent components' maximum and minimum intensity; the optical
    // model defines the intensity modes for one component.)
    problem = "the optical model defines the intensity blend modes for one component only";
  }
  if (problem.empty())
  {
    problem = hvvtk::findViewProblem(renderer, volume);
  }
  if (!problem.empty())
  {
    vtkErrorMacro(<< "Cannot compute the reference: " << problem << ".");
    return false;
  }
  vtkVolumeProperty* property = volume->GetProperty();
  hv::ReferenceFrame frame;
  hv::PiecewiseLinear rgb[3];
  if (!nodesOf(property, rgb) || !nodesOf(property->GetScalarOpacity(0), frame.opacity))
  {
    vtkErrorMacro(<< "Cannot compute the reference: the transfer functions must be RGB (or gray) "
                     "and piecewise linear (midpoint 0.5, sharpness 0 at every node).");
    return false;
  }
  frame.red = rgb[0];
  frame.green = rgb[1];
  frame.blue = rgb[2];
  if (!gradientOpacityNodes(property, 0, frame.gradientOpacity, frame.useGradientOpacity))
  {
    vtkErrorMacro(<< "Cannot compute the reference: the gradient-opacity function must be "
                     "piecewise linear (midpoint 0.5, sharpness 0 at every node).");
    return false;
  }
  frame.lighting = hvvtk::lightsOf(renderer);

  const hvvtk::VolumeData data =
    hvvtk::describeVolume(image, scalars, hvvtk::opacityComponent(scalars, property));
  int width = 0;
  int height = 0;
  int x0 = 0;
  int y0 = 0;
  renderer->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);
  frame.volume = data.view;
  frame.indexToWorld = hvvtk::indexToWorld(volume, data);
  frame.worldToNdc = hvvtk::worldToNdc(renderer);
  frame.width = width;
  frame.height = height;
  frame.unitDistance = property->GetScalarOpacityUnitDistance(0);
  frame.shading.enabled = property->GetShade(0) != 0;
  frame.shading.ambient = property->GetAmbient(0);
  frame.shading.diffuse = property->GetDiffuse(0);
  frame.shading.specular = property->GetSpecular(0);
  frame.shading.specularPower = property->GetSpecularPower(0);
  frame.scalarRange[0] = data.scalarRange[0];
  frame.scalarRange[1] = data.scalarRange[1];
  const double* background = renderer->GetBackground();
  frame.background = glm::dvec3(background[0], background[1], background[2]);
  hvvtk::blendModeOf(mapper->GetBlendMode(), frame.blendMode);
  frame.averageRange[0] = mapper->GetAverageIPScalarRange()[0];
  frame.averageRange[1] = mapper->GetAverageIPScalarRange()[1];
  // Dependent components: colour by component 0 through the colour function (2 components), or
  // RGB components 0-2 of unsigned char data (4 components).
  const bool dependent = data.components > 1 && !property->GetIndependentComponents();
  if (dependent && data.components == 2)
  {
    frame.colorComponents = 1;
    frame.colorVolumes[0] = data.componentViews[0];
  }
  else if (dependent && data.components == 4)
  {
    frame.colorComponents = 3;
    for (int c = 0; c < 3; ++c)
    {
      frame.colorVolumes[c] = data.componentViews[c];
    }
    frame.colorScale = 1.0 / 255.0;
  }
  if (data.components > 1 && property->GetIndependentComponents())
  {
    // Independent components: each with its own functions, weight and shading.
    for (int c = 0; c < data.components; ++c)
    {
      hv::ReferenceComponent component;
      hv::PiecewiseLinear crgb[3];
      if (!nodesOf(property, crgb, c) || !nodesOf(property->GetScalarOpacity(c), component.opacity))
      {
        vtkErrorMacro(<< "Cannot compute the reference: the transfer functions of component " << c
                      << " must be RGB (or gray) and piecewise linear (midpoint 0.5, sharpness 0 "
                         "at every node).");
        return false;
      }
      component.volume = data.componentViews[c];
      component.red = crgb[0];
      component.green = crgb[1];
      component.blue = crgb[2];
      component.unitDistance = property->GetScalarOpacityUnitDistance(c);
      component.weight = property->GetComponentWeight(c);
      component.shading.enabled = property->GetShade(c) != 0;
      component.shading.ambient = property->GetAmbient(c);
      component.shading.diffuse = property->GetDiffuse(c);
      component.shading.specular = property->GetSpecular(c);
      component.shading.specularPower = property->GetSpecularPower(c);
      component.scalarRange[0] = data.componentRanges[c][0];
      component.scalarRange[1] = data.componentRanges[c][1];
      if (!gradientOpacityNodes(
            property, c, component.gradientOpacity, component.useGradientOpacity))
      {
        vtkErrorMacro(<< "Cannot compute the reference: the gradient-opacity function of "
                         "component "
                      << c << " must be piecewise linear (midpoint 0.5, sharpness 0 at every "
                      << "node).");
        return false;
      }
      frame.components.push_back(component);
    }
  }
  frame.stepFraction = this->StepFraction;
  frame.kept = hvvtk::keptRegion(mapper, data);
  frame.threads = this->NumberOfThreads;

  vtkNew<vtkFloatArray> pixels;
  pixels->SetName("reference");
  pixels->SetNumberOfComponents(3);
  pixels->SetNumberOfTuples(static_cast<vtkIdType>(width) * height);
  this->LastStep = hv::renderReference(frame, pixels->GetPointer(0));

  auto output = vtkSmartPointer<vtkImageData>::New();
  output->SetDimensions(width, height, 1);
  output->GetPointData()->SetScalars(pixels);
  this->Output = output;
  this->LastComputeTime =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  this->Modified();
  return true;
}

//------------------------------------------------------------------------------
void vtkHybridVolumeReference::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StepFraction: " << this->StepFraction << " of the smallest spacing\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads
     << (this->NumberOfThreads == 0 ? " (all)" : "") << "\n";
  os << indent << "LastComputeTime: " << this->LastComputeTime << " s\n";
  os << indent << "LastStep: " << this->LastStep << "\n";
}
