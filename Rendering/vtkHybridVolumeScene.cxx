#include "vtkHybridVolumeScene.h"

#include "hvRayGeometry.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix3x3.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace hvvtk
{
glm::dmat4 toGlm(const vtkMatrix4x4* m)
{
  glm::dmat4 result;
  for (int row = 0; row < 4; ++row)
  {
    for (int col = 0; col < 4; ++col)
    {
      result[col][row] = m->GetElement(row, col);
    }
  }
  return result;
}

bool scalarTypeOf(int vtkType, hv::ScalarType& type)
{
  switch (vtkType)
  {
    case VTK_UNSIGNED_CHAR:
      type = hv::ScalarType::UInt8;
      return true;
    case VTK_SHORT:
      type = hv::ScalarType::Int16;
      return true;
    case VTK_UNSIGNED_SHORT:
      type = hv::ScalarType::UInt16;
      return true;
    case VTK_FLOAT:
      type = hv::ScalarType::Float32;
      return true;
    default:
      return false;
  }
}

namespace
{
const char* blendModeName(int mode)
{
  switch (mode)
  {
    case vtkVolumeMapper::COMPOSITE_BLEND:
      return "COMPOSITE_BLEND";
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      return "MAXIMUM_INTENSITY_BLEND";
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      return "MINIMUM_INTENSITY_BLEND";
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      return "AVERAGE_INTENSITY_BLEND";
    case vtkVolumeMapper::ADDITIVE_BLEND:
      return "ADDITIVE_BLEND";
    case vtkVolumeMapper::ISOSURFACE_BLEND:
      return "ISOSURFACE_BLEND";
    case vtkVolumeMapper::SLICE_BLEND:
      return "SLICE_BLEND";
    default:
      return "an unknown blend mode";
  }
}
}

namespace
{
/// Finite entries and a determinant that is neither zero nor lost to rounding, relative to the
/// matrix's scale.
bool isUsableMatrix(const glm::dmat3& m)
{
  double largest = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    for (int r = 0; r < 3; ++r)
    {
      if (!std::isfinite(m[c][r]))
      {
        return false;
      }
      largest = std::max(largest, std::abs(m[c][r]));
    }
  }
  return largest > 0.0 && std::abs(glm::determinant(m / largest)) > 1e-12;
}

bool isFinite(const glm::dmat4& m)
{
  for (int c = 0; c < 4; ++c)
  {
    for (int r = 0; r < 4; ++r)
    {
      if (!std::isfinite(m[c][r]))
      {
        return false;
      }
    }
  }
  return true;
}
}

namespace
{
/// Why the mapper's cropping planes or clipping planes cannot define a kept region, or "".
std::string findKeptRegionProblem(vtkVolumeMapper* mapper)
{
  if (mapper->GetCropping())
  {
    const double* planes = mapper->GetCroppingRegionPlanes();
    if (!std::all_of(planes, planes + 6, [](double p) { return std::isfinite(p); }))
    {
      return "the cropping region planes are not finite (vtkVolumeMapper::"
             "SetCroppingRegionPlanes)";
    }
  }
  vtkPlaneCollection* clipping = mapper->GetClippingPlanes();
  for (int i = 0; clipping && i < clipping->GetNumberOfItems(); ++i)
  {
    vtkPlane* plane = clipping->GetItem(i);
    const double* n = plane ? plane->GetNormal() : nullptr;
    const double* o = plane ? plane->GetOrigin() : nullptr;
    const bool finite = n && std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2]) &&
      std::isfinite(o[0]) && std::isfinite(o[1]) && std::isfinite(o[2]);
    if (!finite || (n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0))
    {
      std::ostringstream s;
      s << "clipping plane " << i << " of " << clipping->GetNumberOfItems()
        << " has a zero or non-finite normal or a non-finite origin (vtkPlane::SetNormal, "
           "SetOrigin)";
      return s.str();
    }
  }
  return std::string();
}
}

std::string findInputProblem(vtkVolumeMapper* mapper, vtkVolume* volume, bool allowIsoSurface,
  vtkImageData*& image, vtkDataArray*& scalars)
{
  image = nullptr;
  scalars = nullptr;
  if (mapper->GetNumberOfInputConnections(0) == 0 && !mapper->GetInputDataObject(0, 0))
  {
    return "no input: set an input connection or input data (vtkImageData)";
  }
  if (mapper->GetNumberOfInputConnections(0) > 0 && mapper->GetInputAlgorithm())
  {
    mapper->GetInputAlgorithm()->Update();
  }
  image = vtkImageData::SafeDownCast(mapper->GetInputDataObject(0, 0));
  if (!image)
  {
    return "the input is not a vtkImageData";
  }
  const int* extent = image->GetExtent();
  if (extent[1] < extent[0] || extent[3] < extent[2] || extent[5] < extent[4])
  {
    return "the input has an empty extent";
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    std::ostringstream s;
    s << "the input has " << dims[0] << " x " << dims[1] << " x " << dims[2]
      << " points: at least 2 along each axis are needed";
    return s.str();
  }
  int cellFlag = 0;
  scalars = vtkAbstractMapper::GetScalars(image, mapper->GetScalarMode(),
    mapper->GetArrayAccessMode(), mapper->GetArrayId(), mapper->GetArrayName(), cellFlag);
  if (!scalars)
  {
    return "the input has no scalars to render";
  }
  if (cellFlag)
  {
    return "the input's scalars are cell data: point scalars are needed";
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    std::ostringstream s;
    s << "the scalars '" << (scalars->GetName() ? scalars->GetName() : "") << "' have "
      << scalars->GetNumberOfComponents() << " components: only one is supported";
    return s.str();
  }
  hv::ScalarType type;
  if (!scalarTypeOf(scalars->GetDataType(), type))
  {
    std::ostringstream s;
    s << "scalars of type " << scalars->GetDataTypeAsString()
      << " are not supported (unsigned char, short, unsigned short or float)";
    return s.str();
  }
  if (scalars->GetNumberOfTuples() != static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2])
  {
    return "the number of scalars does not match the image dimensions";
  }
  const double* spacing = image->GetSpacing();
  const double* origin = image->GetOrigin();
  for (int axis = 0; axis < 3; ++axis)
  {
    if (!std::isfinite(spacing[axis]) || spacing[axis] == 0.0)
    {
      std::ostringstream s;
      s << "the input's spacing is (" << spacing[0] << ", " << spacing[1] << ", " << spacing[2]
        << "): every spacing must be finite and non-zero (vtkImageData::SetSpacing)";
      return s.str();
    }
    if (!std::isfinite(origin[axis]))
    {
      return "the input's origin is not finite (vtkImageData::SetOrigin)";
    }
  }
  glm::dmat3 direction;
  for (int row = 0; row < 3; ++row)
  {
    for (int col = 0; col < 3; ++col)
    {
      direction[col][row] = image->GetDirectionMatrix()->GetElement(row, col);
    }
  }
  if (!isUsableMatrix(direction))
  {
    return "the input's direction matrix is not finite or not invertible "
           "(vtkImageData::SetDirectionMatrix)";
  }
  const int blendMode = mapper->GetBlendMode();
  const bool isoSurface = allowIsoSurface && blendMode == vtkVolumeMapper::ISOSURFACE_BLEND;
  if (blendMode != vtkVolumeMapper::COMPOSITE_BLEND && !isoSurface)
  {
    return std::string("blend mode ") + blendModeName(blendMode) + " is not supported: use " +
      (allowIsoSurface ? "COMPOSITE_BLEND or ISOSURFACE_BLEND" : "COMPOSITE_BLEND");
  }
  std::string keptProblem = findKeptRegionProblem(mapper);
  if (!keptProblem.empty())
  {
    return keptProblem;
  }
  vtkVolumeProperty* property = volume ? volume->GetProperty() : nullptr;
  if (!property)
  {
    return "the volume has no property";
  }
  if (isoSurface && property->GetIsoSurfaceValues()->GetNumberOfContours() == 0)
  {
    return "ISOSURFACE_BLEND needs at least one iso value "
           "(vtkVolumeProperty::GetIsoSurfaceValues()->SetValue)";
  }
  if (property->GetTransferFunctionMode() != vtkVolumeProperty::TF_1D)
  {
    return "2D transfer functions are not supported: use TransferFunctionMode TF_1D";
  }
  if (!(property->GetScalarOpacityUnitDistance(0) > 0.0) ||
    !std::isfinite(property->GetScalarOpacityUnitDistance(0)))
  {
    return "the property's ScalarOpacityUnitDistance must be positive and finite";
  }
  return std::string();
}

VolumeData describeVolume(vtkImageData* image, vtkDataArray* scalars)
{
  VolumeData data;
  int dims[3];
  image->GetDimensions(dims);
  data.view.data = scalars->GetVoidPointer(0);
  scalarTypeOf(scalars->GetDataType(), data.view.type);
  data.view.dims = glm::ivec3(dims[0], dims[1], dims[2]);
  if (data.view.type == hv::ScalarType::Float32)
  {
    // The range of the finite values (non-finite voxels add nothing), and how many others.
    const float* values = static_cast<const float*>(data.view.data);
    const vtkIdType count = scalars->GetNumberOfTuples();
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    for (vtkIdType i = 0; i < count; ++i)
    {
      const float v = values[i];
      if (std::isfinite(v))
      {
        low = std::min(low, static_cast<double>(v));
        high = std::max(high, static_cast<double>(v));
      }
      else
      {
        ++data.nonFiniteCount;
      }
    }
    data.scalarRange[0] = low <= high ? low : 0.0;
    data.scalarRange[1] = low <= high ? high : 1.0;
  }
  else
  {
    scalars->GetRange(data.scalarRange, 0);
  }
  const double* origin = image->GetOrigin();
  const double* spacing = image->GetSpacing();
  const int* extent = image->GetExtent();
  vtkMatrix3x3* direction = image->GetDirectionMatrix();
  for (int row = 0; row < 3; ++row)
  {
    double offset = origin[row];
    for (int col = 0; col < 3; ++col)
    {
      const double d = direction->GetElement(row, col) * spacing[col];
      data.indexToData[col][row] = d;
      offset += d * extent[2 * col];
    }
    data.indexToData[3][row] = offset;
  }
  return data;
}

hv::KeptRegion keptRegion(vtkVolumeMapper* mapper, const VolumeData& data)
{
  hv::KeptRegion region;
  region.cropping = mapper->GetCropping() != 0;
  region.indexToCropping = data.indexToData;
  const double* planes = mapper->GetCroppingRegionPlanes();
  std::copy(planes, planes + 6, region.croppingPlanes);
  region.croppingFlags = static_cast<std::uint32_t>(mapper->GetCroppingRegionFlags());
  vtkPlaneCollection* clipping = mapper->GetClippingPlanes();
  for (int i = 0; clipping && i < clipping->GetNumberOfItems(); ++i)
  {
    vtkPlane* plane = clipping->GetItem(i);
    const glm::dvec3 normal(plane->GetNormal()[0], plane->GetNormal()[1], plane->GetNormal()[2]);
    const glm::dvec3 origin(plane->GetOrigin()[0], plane->GetOrigin()[1], plane->GetOrigin()[2]);
    // Scaled to a unit normal, so that the plane's value is a distance (for margins).
    const double length = glm::length(normal);
    region.clippingPlanes.emplace_back(normal / length, -glm::dot(normal, origin) / length);
  }
  return region;
}

glm::dmat4 indexToWorld(vtkVolume* volume, const VolumeData& data)
{
  return toGlm(volume->GetMatrix()) * data.indexToData;
}

glm::dmat4 worldToNdc(vtkRenderer* renderer)
{
  return toGlm(renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
    renderer->GetTiledAspectRatio(), -1, 1));
}

glm::dvec4 eyeDepthPlane(vtkRenderer* renderer)
{
  vtkMatrix4x4* view = renderer->GetActiveCamera()->GetViewTransformMatrix();
  return -glm::dvec4(
    view->GetElement(2, 0), view->GetElement(2, 1), view->GetElement(2, 2), view->GetElement(2, 3));
}

std::string findViewProblem(vtkRenderer* renderer, vtkVolume* volume)
{
  const glm::dmat4 projection = worldToNdc(renderer);
  if (!isFinite(projection) || !(std::abs(glm::determinant(projection)) > 0.0))
  {
    return "the camera's projection is not finite or not invertible: check the camera's "
           "position, focal point, view up, view angle, parallel scale and clipping range";
  }
  const glm::dmat4 placement = toGlm(volume->GetMatrix());
  if (!isFinite(placement) || !isUsableMatrix(glm::dmat3(placement)))
  {
    return "the vtkVolume's matrix (position, orientation, scale, user matrix) is not finite or "
           "not invertible";
  }
  return std::string();
}

void sampleColor(vtkVolumeProperty* property, double low, double high, int count, double* rgb)
{
  if (property->GetColorChannels(0) == 3)
  {
    property->GetRGBTransferFunction(0)->GetTable(low, high, count, rgb);
    return;
  }
  std::vector<double> gray(count);
  property->GetGrayTransferFunction(0)->GetTable(low, high, count, gray.data());
  for (int i = 0; i < count; ++i)
  {
    rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = gray[i];
  }
}

void colorAt(vtkVolumeProperty* property, double value, double rgb[3])
{
  if (property->GetColorChannels(0) == 3)
  {
    property->GetRGBTransferFunction(0)->GetColor(value, rgb);
    return;
  }
  rgb[0] = rgb[1] = rgb[2] = property->GetGrayTransferFunction(0)->GetValue(value);
}

vtkMTimeType colorTime(vtkVolumeProperty* property)
{
  return property->GetColorChannels(0) == 3 ? property->GetRGBTransferFunction(0)->GetMTime()
                                            : property->GetGrayTransferFunction(0)->GetMTime();
}

hv::BasicLighting<double> lightsOf(vtkRenderer* renderer)
{
  using Light = hv::BasicLight<double>;
  hv::BasicLighting<double> lighting;
  lighting.lights.clear();
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
  {
    if (!light->GetSwitch())
    {
      continue;
    }
    Light l;
    const double intensity = light->GetIntensity();
    const double* diffuse = light->GetDiffuseColor();
    const double* specular = light->GetSpecularColor();
    l.diffuse = intensity * glm::dvec3(diffuse[0], diffuse[1], diffuse[2]);
    l.specular = intensity * glm::dvec3(specular[0], specular[1], specular[2]);
    double position[3];
    double focal[3];
    light->GetTransformedPosition(position);
    light->GetTransformedFocalPoint(focal);
    const glm::dvec3 p(position[0], position[1], position[2]);
    const glm::dvec3 f(focal[0], focal[1], focal[2]);
    const glm::dvec3 towards = p - f;
    if (light->LightTypeIsHeadlight())
    {
      l.kind = Light::Kind::Headlight;
    }
    else if (!light->GetPositional())
    {
      // At infinity in the direction of its position from its focal point.
      if (!(glm::length(towards) > 0.0) || !std::isfinite(glm::length(towards)))
      {
        continue; // no direction: VTK lights nothing with it either
      }
      l.kind = Light::Kind::Directional;
      l.toLight = glm::normalize(towards);
    }
    else
    {
      l.kind = Light::Kind::Positional;
      l.position = p;
      l.axis = glm::length(towards) > 0.0 ? -glm::normalize(towards) : glm::dvec3(0.0, 0.0, -1.0);
      const double* attenuation = light->GetAttenuationValues();
      l.attenuation = glm::dvec3(attenuation[0], attenuation[1], attenuation[2]);
      // vtkLight: a cone angle of 90 degrees or more is no spot light, just a positional light.
      const double cone = light->GetConeAngle();
      l.coneCos = cone < 90.0 ? std::cos(vtkMath::RadiansFromDegrees(cone)) : -1.0;
      l.exponent = light->GetExponent();
    }
    lighting.lights.push_back(l);
  }
  return lighting;
}

vtkPiecewiseFunction* gradientOpacityOf(vtkVolumeProperty* property, int component)
{
  // GetGradientOpacity() would create a default function (and make HasGradientOpacity true).
  return property->HasGradientOpacity(component) && !property->GetDisableGradientOpacity(component)
    ? property->GetStoredGradientOpacity(component)
    : nullptr;
}

bool isConstantFunction(vtkPiecewiseFunction* f, double& value)
{
  const int size = f->GetSize();
  if (size == 0)
  {
    value = 0.0; // vtkPiecewiseFunction::GetValue of an empty function
    return true;
  }
  double first[4];
  f->GetNodeValue(0, first);
  for (int i = 1; i < size; ++i)
  {
    double node[4];
    f->GetNodeValue(i, node);
    if (node[1] != first[1])
    {
      return false;
    }
  }
  // Without clamping the function is 0 outside its nodes.
  if (!f->GetClamping() && first[1] != 0.0)
  {
    return false;
  }
  value = std::min(std::max(first[1], 0.0), 1.0);
  return true;
}

double halfSmallestSpacing(const glm::dmat4& indexToWorld)
{
  return 0.5 * hv::smallestSpacing(indexToWorld);
}
}
