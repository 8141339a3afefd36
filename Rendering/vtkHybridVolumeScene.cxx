#include "vtkHybridVolumeScene.h"

#include "hvRayGeometry.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkHybridVolumeMapper.h"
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
    case VTK_SIGNED_CHAR:
      type = hv::ScalarType::Int8;
      return true;
    case VTK_CHAR:
      type = hv::scalarTypeFor<char>();
      return true;
    case VTK_SHORT:
      type = hv::scalarTypeFor<short>();
      return true;
    case VTK_UNSIGNED_SHORT:
      type = hv::scalarTypeFor<unsigned short>();
      return true;
    case VTK_INT:
      type = hv::scalarTypeFor<int>();
      return true;
    case VTK_UNSIGNED_INT:
      type = hv::scalarTypeFor<unsigned int>();
      return true;
    case VTK_LONG:
      type = hv::scalarTypeFor<long>();
      return true;
    case VTK_UNSIGNED_LONG:
      type = hv::scalarTypeFor<unsigned long>();
      return true;
    case VTK_LONG_LONG:
      type = hv::scalarTypeFor<long long>();
      return true;
    case VTK_UNSIGNED_LONG_LONG:
      type = hv::scalarTypeFor<unsigned long long>();
      return true;
    case VTK_ID_TYPE:
      type = hv::scalarTypeFor<vtkIdType>();
      return true;
    case VTK_FLOAT:
      type = hv::ScalarType::Float32;
      return true;
    case VTK_DOUBLE:
      type = hv::ScalarType::Float64;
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

bool blendModeOf(int vtkBlendMode, hv::BlendMode& mode)
{
  switch (vtkBlendMode)
  {
    case vtkVolumeMapper::COMPOSITE_BLEND:
      mode = hv::BlendMode::Composite;
      return true;
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      mode = hv::BlendMode::MaximumIntensity;
      return true;
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      mode = hv::BlendMode::MinimumIntensity;
      return true;
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      mode = hv::BlendMode::AverageIntensity;
      return true;
    case vtkVolumeMapper::ADDITIVE_BLEND:
      mode = hv::BlendMode::Additive;
      return true;
    default:
      mode = hv::BlendMode::Composite;
      return false;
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
/// Whether the n numbers from v on are all finite.
bool allFinite(const double* v, int n)
{
  return std::all_of(v, v + n, [](double x) { return std::isfinite(x); });
}

/// Why the mapper's cropping planes or clipping planes cannot define a kept region, or "".
std::string findKeptRegionProblem(vtkVolumeMapper* mapper)
{
  if (mapper->GetCropping())
  {
    const double* planes = mapper->GetCroppingRegionPlanes();
    if (!allFinite(planes, 6))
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

namespace
{
/// The first node of `function` (vtkPiecewiseFunction or vtkColorTransferFunction: its
/// GetNodeValue fields, `fields` of them) with a field that is not finite, as text; empty where
/// there is none.
template <typename Function, int fields>
std::string nonFiniteNode(Function* function)
{
  for (int i = 0; function && i < function->GetSize(); ++i)
  {
    double node[fields];
    function->GetNodeValue(i, node);
    if (!allFinite(node, fields))
    {
      std::ostringstream s;
      s << "node " << i << " (";
      for (int f = 0; f < fields; ++f)
      {
        s << (f ? ", " : "") << node[f];
      }
      s << ")";
      return s.str();
    }
  }
  return std::string();
}

/// Numbers of the property's component c that are not finite: the nodes of its transfer
/// functions, and, where it is shaded, its Phong coefficients. They would reach the image as
/// some other setting (a NaN opacity node as a different opacity) or as NaN pixels.
std::string findPropertyNumberProblem(vtkVolumeProperty* property, int c)
{
  auto problem = [c](const char* what, const std::string& node)
  {
    std::ostringstream s;
    s << "the property's " << what << " (component " << c << ") has a value that is not finite: "
      << node;
    return s.str();
  };
  std::string node = nonFiniteNode<vtkPiecewiseFunction, 4>(property->GetScalarOpacity(c));
  if (!node.empty())
  {
    return problem("scalar opacity function", node);
  }
  node = property->GetColorChannels(c) == 3
    ? nonFiniteNode<vtkColorTransferFunction, 6>(property->GetRGBTransferFunction(c))
    : nonFiniteNode<vtkPiecewiseFunction, 4>(property->GetGrayTransferFunction(c));
  if (!node.empty())
  {
    return problem("color transfer function", node);
  }
  node = nonFiniteNode<vtkPiecewiseFunction, 4>(gradientOpacityOf(property, c));
  if (!node.empty())
  {
    return problem("gradient opacity function", node);
  }
  if (property->GetShade(c))
  {
    const double phong[4] = { property->GetAmbient(c), property->GetDiffuse(c),
      property->GetSpecular(c), property->GetSpecularPower(c) };
    if (!allFinite(phong, 4))
    {
      std::ostringstream s;
      s << "the property's Ambient, Diffuse, Specular and SpecularPower (component " << c
        << ") must be finite where it is shaded; they are " << phong[0] << ", " << phong[1]
        << ", " << phong[2] << ", " << phong[3];
      return s.str();
    }
  }
  return std::string();
}
}

vtkDataArray* vectorModeScalars(vtkDataArray* scalars, bool independent, int mode, int component,
  DerivedScalars& derived)
{
  const int components = scalars->GetNumberOfComponents();
  if (components < 2 || (mode != 0 && !(mode == 1 && independent)))
  {
    return scalars;
  }
  component = mode == 1 ? std::min(std::max(component, 0), components - 1) : -1;
  if (derived.array && derived.source == scalars && derived.sourceTime == scalars->GetMTime() &&
    derived.mode == mode && derived.component == component)
  {
    return derived.array;
  }
  const vtkIdType count = scalars->GetNumberOfTuples();
  vtkSmartPointer<vtkDataArray> out;
  const std::string name = scalars->GetName() ? scalars->GetName() : "";
  if (mode == 1)
  {
    out = vtkSmartPointer<vtkDataArray>::Take(scalars->NewInstance());
    out->SetNumberOfComponents(1);
    out->SetNumberOfTuples(count);
    out->CopyComponent(0, scalars, component);
    out->SetName((name + " " + std::to_string(component)).c_str());
  }
  else
  {
    if (scalars->GetDataType() == VTK_DOUBLE)
    {
      out = vtkSmartPointer<vtkDoubleArray>::New();
    }
    else
    {
      out = vtkSmartPointer<vtkFloatArray>::New();
    }
    out->SetNumberOfTuples(count);
    for (vtkIdType i = 0; i < count; ++i)
    {
      double sum = 0.0;
      for (int c = 0; c < components; ++c)
      {
        const double v = scalars->GetComponent(i, c);
        sum += v * v;
      }
      out->SetComponent(i, 0, std::sqrt(sum));
    }
    out->SetName((name + " Magnitude").c_str());
  }
  derived.array = out;
  derived.source = scalars;
  derived.sourceTime = scalars->GetMTime();
  derived.mode = mode;
  derived.component = component;
  return out;
}

std::string findInputProblem(vtkVolumeMapper* mapper, vtkVolume* volume, bool allowIsoSurface,
  vtkImageData*& image, vtkDataArray*& scalars, DerivedScalars& derived)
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
  if (cellFlag == 2)
  {
    return "the selected scalars are field data of the image, neither point nor cell data";
  }
  if (cellFlag == 1 && (dims[0] < 3 || dims[1] < 3 || dims[2] < 3))
  {
    std::ostringstream s;
    s << "the input's scalars are cell data over " << dims[0] - 1 << " x " << dims[1] - 1 << " x "
      << dims[2] - 1 << " cells: at least 2 along each axis are needed";
    return s.str();
  }
  vtkVolumeProperty* volumeProperty = volume ? volume->GetProperty() : nullptr;
  const bool independent = !volumeProperty || volumeProperty->GetIndependentComponents();
  if (auto* hybrid = vtkHybridVolumeMapper::SafeDownCast(mapper))
  {
    scalars = vectorModeScalars(
      scalars, independent, hybrid->GetVectorMode(), hybrid->GetVectorComponent(), derived);
  }
  const int components = scalars->GetNumberOfComponents();
  if (components > 4 || (!independent && components != 1 && components != 2 && components != 4))
  {
    std::ostringstream s;
    s << "the scalars '" << (scalars->GetName() ? scalars->GetName() : "") << "' have "
      << components << " components: "
      << (independent ? "at most 4 independent components are supported"
                      : "dependent components must be 2 or 4");
    return s.str();
  }
  if (!independent && components == 4 && scalars->GetDataType() != VTK_UNSIGNED_CHAR)
  {
    return std::string("4 dependent components (RGBA) must be unsigned char, as VTK requires; "
                       "these are ") +
      scalars->GetDataTypeAsString();
  }
  hv::ScalarType type;
  if (!scalarTypeOf(scalars->GetDataType(), type))
  {
    std::ostringstream s;
    s << "scalars of type " << scalars->GetDataTypeAsString()
      << " are not supported: use a numeric type (char, short, int, long, long long, their "
         "signed and unsigned variants, float or double)";
    return s.str();
  }
  const vtkIdType expected = cellFlag == 1
    ? static_cast<vtkIdType>(dims[0] - 1) * (dims[1] - 1) * (dims[2] - 1)
    : static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  if (scalars->GetNumberOfTuples() != expected)
  {
    return cellFlag == 1 ? "the number of cell scalars does not match the image's cells"
                         : "the number of scalars does not match the image dimensions";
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
  hv::BlendMode coreMode;
  if (!blendModeOf(blendMode, coreMode) && !isoSurface)
  {
    return std::string("blend mode ") + blendModeName(blendMode) +
      " is not supported: use COMPOSITE_BLEND, MAXIMUM_INTENSITY_BLEND, MINIMUM_INTENSITY_BLEND, "
      "AVERAGE_INTENSITY_BLEND, ADDITIVE_BLEND" +
      (allowIsoSurface ? " or ISOSURFACE_BLEND" : "");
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
  if (isoSurface && components > 1)
  {
    return "ISOSURFACE_BLEND is not supported with multi-component scalars";
  }
  // Components in maximum or minimum intensity, as vtkFixedPointVolumeRayCastMapper renders
  // them: dependent ones the extremum of the opacity component, coloured by the components at its
  // point; independent ones each component's extremum, their weighted colours added.
  const bool extremum = blendMode == vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND ||
    blendMode == vtkVolumeMapper::MINIMUM_INTENSITY_BLEND;
  if (components > 1 && blendMode != vtkVolumeMapper::COMPOSITE_BLEND && !isoSurface && !extremum)
  {
    return std::string("blend mode ") + blendModeName(blendMode) +
      " is not supported with multi-component scalars: use COMPOSITE_BLEND, "
      "MAXIMUM_INTENSITY_BLEND or MINIMUM_INTENSITY_BLEND";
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
  // The intensity blend modes classify single values and iso-surfaces are opaque: a gradient
  // opacity that is not a constant (which scales the opacity) is composite blending's only.
  double gradientConstant = 0.0;
  vtkPiecewiseFunction* mainGradientOpacity = gradientOpacityOf(property, 0);
  if (blendMode != vtkVolumeMapper::COMPOSITE_BLEND && mainGradientOpacity &&
    !isConstantFunction(mainGradientOpacity, gradientConstant))
  {
    return std::string("gradient opacity is not supported with blend mode ") +
      blendModeName(blendMode) + ": remove it or DisableGradientOpacityOn()";
  }
  for (int c = 0; c < (independent ? components : 1); ++c)
  {
    if (!(property->GetScalarOpacityUnitDistance(c) > 0.0) ||
      !std::isfinite(property->GetScalarOpacityUnitDistance(c)))
    {
      return "the property's ScalarOpacityUnitDistance must be positive and finite";
    }
    std::string numberProblem = findPropertyNumberProblem(property, c);
    if (!numberProblem.empty())
    {
      return numberProblem;
    }
  }
  return std::string();
}

bool isCellData(vtkImageData* image, vtkDataArray* scalars)
{
  int dims[3];
  image->GetDimensions(dims);
  const vtkIdType points = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  return scalars->GetNumberOfTuples() != points &&
    scalars->GetNumberOfTuples() == image->GetNumberOfCells();
}

int opacityComponent(vtkDataArray* scalars, vtkVolumeProperty* property)
{
  const int n = scalars ? scalars->GetNumberOfComponents() : 1;
  return n > 1 && property && !property->GetIndependentComponents() ? n - 1 : 0;
}

VolumeData describeVolume(vtkImageData* image, vtkDataArray* scalars, int mainComponent)
{
  VolumeData data;
  int dims[3];
  image->GetDimensions(dims);
  hv::ScalarType type = hv::ScalarType::UInt8;
  scalarTypeOf(scalars->GetDataType(), type);
  // Cell data: a sample at each cell centre, half a cell in from the points; the volume's box is
  // still the image's point bounds (the outer half cells clamped), as VTK's GPU mapper has it.
  data.cellData = isCellData(image, scalars);
  const int cells = data.cellData ? 1 : 0;
  const glm::ivec3 sampleDims(dims[0] - cells, dims[1] - cells, dims[2] - cells);
  data.components = std::min(std::max(scalars->GetNumberOfComponents(), 1), 4);
  data.mainComponent = std::min(std::max(mainComponent, 0), data.components - 1);
  const vtkIdType count = scalars->GetNumberOfTuples();
  for (int c = 0; c < data.components; ++c)
  {
    hv::VolumeView& view = data.componentViews[c];
    vtkDataArray* values = scalars;
    if (data.components > 1)
    {
      // Each component contiguous, so that every sampling path reads it as one scalar.
      vtkSmartPointer<vtkDataArray> copy =
        vtkSmartPointer<vtkDataArray>::Take(scalars->NewInstance());
      copy->SetNumberOfComponents(1);
      copy->SetNumberOfTuples(count);
      copy->CopyComponent(0, scalars, c);
      data.componentCopies.push_back(copy);
      values = copy;
    }
    view.data = values->GetVoidPointer(0);
    view.type = type;
    view.dims = sampleDims;
    view.boxMargin = data.cellData ? 0.5 : 0.0;
    double* range = data.componentRanges[c];
    if (hv::isFloatingPoint(type))
    {
      // The range of the finite values (non-finite voxels add nothing), and how many others.
      auto finiteRange = [&](const auto* v)
      {
        double low = std::numeric_limits<double>::infinity();
        double high = -low;
        for (vtkIdType i = 0; i < count; ++i)
        {
          const double x = static_cast<double>(v[i]);
          if (std::isfinite(x))
          {
            low = std::min(low, x);
            high = std::max(high, x);
          }
          else
          {
            ++data.nonFiniteCount;
          }
        }
        range[0] = low <= high ? low : 0.0;
        range[1] = low <= high ? high : 1.0;
      };
      if (type == hv::ScalarType::Float32)
      {
        finiteRange(static_cast<const float*>(view.data));
      }
      else
      {
        finiteRange(static_cast<const double*>(view.data));
      }
    }
    else
    {
      values->GetRange(range, 0);
    }
  }
  data.view = data.componentViews[data.mainComponent];
  data.scalarRange[0] = data.componentRanges[data.mainComponent][0];
  data.scalarRange[1] = data.componentRanges[data.mainComponent][1];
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
      offset += d * (extent[2 * col] + (data.cellData ? 0.5 : 0.0));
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
  // The lights shade the volume (lightsOf): a number of a light that is on and not finite would
  // shade it with NaN. (Where no component of the property is shaded, the lights are not used.)
  vtkVolumeProperty* property = volume->GetProperty();
  bool shaded = false;
  for (int c = 0; property && c < VTK_MAX_VRCOMP; ++c)
  {
    shaded = shaded || property->GetShade(c);
  }
  if (!shaded)
  {
    return std::string();
  }
  vtkLightCollection* lights = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  for (int index = 0; vtkLight* light = lights->GetNextLight(it); ++index)
  {
    if (!light->GetSwitch())
    {
      continue;
    }
    // Intensity, colours; position, focal point, cone angle, exponent and attenuation, which a
    // headlight does not read (its position and focal point are the camera's, checked above).
    double numbers[18];
    numbers[0] = light->GetIntensity();
    light->GetDiffuseColor(numbers + 1);
    light->GetSpecularColor(numbers + 4);
    light->GetTransformedPosition(numbers + 7);
    light->GetTransformedFocalPoint(numbers + 10);
    numbers[13] = light->GetConeAngle();
    numbers[14] = light->GetExponent();
    light->GetAttenuationValues(numbers + 15);
    if (!allFinite(numbers, light->LightTypeIsHeadlight() ? 7 : 18))
    {
      std::ostringstream s;
      s << "light " << index << " of the renderer has a number that is not finite (intensity, "
        << "colours, position, focal point, cone angle, exponent or attenuation)";
      return s.str();
    }
  }
  return std::string();
}

void sampleColor(
  vtkVolumeProperty* property, double low, double high, int count, double* rgb, int component)
{
  if (property->GetColorChannels(component) == 3)
  {
    property->GetRGBTransferFunction(component)->GetTable(low, high, count, rgb);
    return;
  }
  std::vector<double> gray(count);
  property->GetGrayTransferFunction(component)->GetTable(low, high, count, gray.data());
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
