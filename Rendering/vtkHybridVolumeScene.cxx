#include "vtkHybridVolumeScene.h"

#include "hvRayGeometry.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkPiecewiseFunction.h"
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
  const int components = scalars->GetNumberOfComponents();
  vtkVolumeProperty* volumeProperty = volume ? volume->GetProperty() : nullptr;
  const bool independent = !volumeProperty || volumeProperty->GetIndependentComponents();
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
  if (blendMode != vtkVolumeMapper::COMPOSITE_BLEND && !isoSurface)
  {
    return std::string("blend mode ") + blendModeName(blendMode) + " is not supported: use " +
      (allowIsoSurface ? "COMPOSITE_BLEND or ISOSURFACE_BLEND" : "COMPOSITE_BLEND");
  }
  if (mapper->GetCropping())
  {
    return "cropping is not supported: turn Cropping off";
  }
  if (mapper->GetClippingPlanes() && mapper->GetClippingPlanes()->GetNumberOfItems() > 0)
  {
    return "clipping planes are not supported: remove them";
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
  if (isoSurface && property->GetIsoSurfaceValues()->GetNumberOfContours() == 0)
  {
    return "ISOSURFACE_BLEND needs at least one iso value "
           "(vtkVolumeProperty::GetIsoSurfaceValues()->SetValue)";
  }
  if (property->GetTransferFunctionMode() != vtkVolumeProperty::TF_1D)
  {
    return "2D transfer functions are not supported: use TransferFunctionMode TF_1D";
  }
  if (property->HasGradientOpacity(0) && !property->GetDisableGradientOpacity(0))
  {
    return "gradient opacity is not supported: remove it or DisableGradientOpacityOn()";
  }
  for (int c = 1; c < (independent ? components : 1); ++c)
  {
    if (property->HasGradientOpacity(c) && !property->GetDisableGradientOpacity(c))
    {
      return "gradient opacity is not supported: remove it or DisableGradientOpacityOn()";
    }
  }
  for (int c = 0; c < (independent ? components : 1); ++c)
  {
    if (!(property->GetScalarOpacityUnitDistance(c) > 0.0) ||
      !std::isfinite(property->GetScalarOpacityUnitDistance(c)))
    {
      return "the property's ScalarOpacityUnitDistance must be positive and finite";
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

double halfSmallestSpacing(const glm::dmat4& indexToWorld)
{
  return 0.5 * hv::smallestSpacing(indexToWorld);
}
}
