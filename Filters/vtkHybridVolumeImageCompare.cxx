#include "vtkHybridVolumeImageCompare.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkHybridVolumeImageCompare);

namespace
{
/// Why `scalars` cannot be compared, or an empty string; `scale` maps its values to 0..1.
std::string checkScalars(vtkDataArray* scalars, const char* which, double& scale)
{
  std::ostringstream s;
  if (!scalars)
  {
    s << "the " << which << " image has no point scalars";
    return s.str();
  }
  if (scalars->GetNumberOfComponents() < 3)
  {
    s << "the " << which << " image has " << scalars->GetNumberOfComponents()
      << " components: RGB or RGBA are needed";
    return s.str();
  }
  switch (scalars->GetDataType())
  {
    case VTK_UNSIGNED_CHAR:
      scale = 1.0 / 255.0;
      return std::string();
    case VTK_FLOAT:
    case VTK_DOUBLE:
      scale = 1.0;
      return std::string();
    default:
      s << "the " << which << " image has scalars of type " << scalars->GetDataTypeAsString()
        << ": unsigned char (0..255), float or double (0..1) are needed";
      return s.str();
  }
}
}

//------------------------------------------------------------------------------
vtkHybridVolumeImageCompare::vtkHybridVolumeImageCompare()
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
void vtkHybridVolumeImageCompare::SetBadPixelThreshold(double threshold)
{
  if (std::isnan(threshold))
  {
    vtkErrorMacro(<< "SetBadPixelThreshold: the value is not a number; BadPixelThreshold stays "
                  << this->BadPixelThreshold << ".");
    return;
  }
  const double clamped = std::min(std::max(threshold, this->GetBadPixelThresholdMinValue()),
    this->GetBadPixelThresholdMaxValue());
  if (this->BadPixelThreshold != clamped)
  {
    this->BadPixelThreshold = clamped;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkHybridVolumeImageCompare::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkHybridVolumeImageCompare::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(),
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 3);
  return 1;
}

//------------------------------------------------------------------------------
int vtkHybridVolumeImageCompare::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->RMSE = this->PSNR = this->MaximumDifference = this->BadPixelFraction = 0.0;
  vtkImageData* test = vtkImageData::GetData(inputVector[0]);
  vtkImageData* reference = vtkImageData::GetData(inputVector[1]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!test || !reference)
  {
    vtkErrorMacro(<< "Two input images are needed: the image (port 0) and the reference (port 1).");
    return 0;
  }
  int testDims[3];
  int referenceDims[3];
  test->GetDimensions(testDims);
  reference->GetDimensions(referenceDims);
  if (!std::equal(testDims, testDims + 3, referenceDims))
  {
    vtkErrorMacro(<< "The images differ in size: " << testDims[0] << " x " << testDims[1] << " x "
                  << testDims[2] << " against " << referenceDims[0] << " x " << referenceDims[1]
                  << " x " << referenceDims[2] << ".");
    return 0;
  }
  vtkDataArray* a = test->GetPointData()->GetScalars();
  vtkDataArray* b = reference->GetPointData()->GetScalars();
  double scaleA = 1.0;
  double scaleB = 1.0;
  std::string problem = checkScalars(a, "first", scaleA);
  if (problem.empty())
  {
    problem = checkScalars(b, "reference", scaleB);
  }
  if (problem.empty() && a->GetNumberOfTuples() != b->GetNumberOfTuples())
  {
    problem = "the images have different numbers of pixels";
  }
  if (!problem.empty())
  {
    vtkErrorMacro(<< "Cannot compare: " << problem << ".");
    return 0;
  }

  const vtkIdType pixels = a->GetNumberOfTuples();
  vtkNew<vtkFloatArray> difference;
  difference->SetName("difference");
  difference->SetNumberOfComponents(3);
  difference->SetNumberOfTuples(pixels);
  double sumOfSquares = 0.0;
  double largest = 0.0;
  vtkIdType bad = 0;
  const double badThreshold = this->BadPixelThreshold / 255.0;
  for (vtkIdType i = 0; i < pixels; ++i)
  {
    double pixelLargest = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      const double d = std::abs(a->GetComponent(i, c) * scaleA - b->GetComponent(i, c) * scaleB);
      difference->SetTypedComponent(i, c, static_cast<float>(d));
      sumOfSquares += d * d;
      pixelLargest = std::max(pixelLargest, d);
    }
    largest = std::max(largest, pixelLargest);
    bad += pixelLargest > badThreshold ? 1 : 0;
  }
  this->RMSE = pixels > 0 ? std::sqrt(sumOfSquares / (3.0 * pixels)) : 0.0;
  this->PSNR = this->RMSE > 0.0 ? 20.0 * std::log10(1.0 / this->RMSE)
                                : std::numeric_limits<double>::infinity();
  this->MaximumDifference = 255.0 * largest;
  this->BadPixelFraction = pixels > 0 ? static_cast<double>(bad) / pixels : 0.0;

  output->SetExtent(test->GetExtent());
  output->SetOrigin(test->GetOrigin());
  output->SetSpacing(test->GetSpacing());
  output->GetPointData()->SetScalars(difference);
  return 1;
}

//------------------------------------------------------------------------------
void vtkHybridVolumeImageCompare::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RMSE: " << this->RMSE << "\n";
  os << indent << "PSNR: " << this->PSNR << " dB\n";
  os << indent << "MaximumDifference: " << this->MaximumDifference << " / 255\n";
  os << indent << "BadPixelFraction: " << this->BadPixelFraction << "\n";
  os << indent << "BadPixelThreshold: " << this->BadPixelThreshold << " / 255\n";
}
