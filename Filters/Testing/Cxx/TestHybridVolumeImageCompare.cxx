// vtkHybridVolumeImageCompare on images with known differences: one pixel off by 51/255 in one
// channel, mixed unsigned char / float inputs, identical images, the errors for bad input, and
// the bad-pixel threshold's refusal of NaN.
#include "vtkHybridVolumeImageCompare.h"

#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <string>

namespace
{
template <typename ArrayType>
vtkSmartPointer<vtkImageData> makeImage(int width, int height, int components, double value)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(width, height, 1);
  vtkNew<ArrayType> scalars;
  scalars->SetNumberOfComponents(components);
  scalars->SetNumberOfTuples(width * height);
  for (int c = 0; c < components; ++c)
  {
    scalars->FillComponent(c, value);
  }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

class ErrorCounter : public vtkCommand
{
public:
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    ++this->Count;
    this->Last += static_cast<const char*>(data);
  }
  int Count = 0;
  std::string Last;
};

bool near(double a, double b, double tolerance)
{
  return std::abs(a - b) <= tolerance;
}
}

int TestHybridVolumeImageCompare(int, char*[])
{
  int failures = 0;
  auto expect = [&](bool ok, const char* what)
  {
    std::cout << (ok ? "ok   " : "FAIL ") << what << "\n";
    failures += ok ? 0 : 1;
  };
  vtkNew<vtkHybridVolumeImageCompare> compare;

  // 10x10 RGB unsigned char zeros against the same with one channel of one pixel at 51 (0.2).
  auto a = makeImage<vtkUnsignedCharArray>(10, 10, 3, 0.0);
  auto b = makeImage<vtkUnsignedCharArray>(10, 10, 3, 0.0);
  b->GetPointData()->GetScalars()->SetComponent(37, 1, 51.0);
  compare->SetInputData(0, a);
  compare->SetInputData(1, b);
  compare->Update();
  const double rmse = std::sqrt(0.2 * 0.2 / 300.0);
  expect(near(compare->GetRMSE(), rmse, 1e-12), "RMSE of one channel off by 0.2 in 300");
  expect(near(compare->GetPSNR(), 20.0 * std::log10(1.0 / rmse), 1e-9), "PSNR = 20 log10(1/RMSE)");
  expect(near(compare->GetMaximumDifference(), 51.0, 1e-9), "maximum 51/255");
  expect(near(compare->GetBadPixelFraction(), 0.01, 1e-12), "one bad pixel in 100");
  vtkImageData* diff = compare->GetOutput();
  expect(near(diff->GetPointData()->GetScalars()->GetComponent(37, 1), 0.2, 1e-6) &&
      diff->GetPointData()->GetScalars()->GetComponent(36, 1) == 0.0,
    "difference image holds |a - b|");

  // A difference of exactly 2/255 is not bad; 3/255 is.
  b->GetPointData()->GetScalars()->SetComponent(37, 1, 2.0);
  b->Modified();
  compare->Update();
  expect(compare->GetBadPixelFraction() == 0.0, "2/255 is not a bad pixel");
  b->GetPointData()->GetScalars()->SetComponent(37, 1, 3.0);
  b->Modified();
  compare->Update();
  expect(near(compare->GetBadPixelFraction(), 0.01, 1e-12), "3/255 is a bad pixel");

  // Mixed types: RGBA unsigned char 255 against float RGB 1.0 (alpha ignored): identical.
  auto white8 = makeImage<vtkUnsignedCharArray>(4, 3, 4, 255.0);
  auto white32 = makeImage<vtkFloatArray>(4, 3, 3, 1.0);
  compare->SetInputData(0, white8);
  compare->SetInputData(1, white32);
  compare->Update();
  expect(compare->GetRMSE() == 0.0 &&
      compare->GetPSNR() == std::numeric_limits<double>::infinity() &&
      compare->GetMaximumDifference() == 0.0,
    "identical images: RMSE 0, PSNR infinite");
  // Float against float with a uniform offset of 0.1: RMSE 0.1, PSNR 20 dB, max 25.5.
  auto grey = makeImage<vtkFloatArray>(4, 3, 3, 0.9);
  compare->SetInputData(0, grey);
  compare->Update();
  expect(near(compare->GetRMSE(), 0.1, 1e-6) && near(compare->GetPSNR(), 20.0, 1e-4) &&
      near(compare->GetMaximumDifference(), 25.5, 1e-4) && compare->GetBadPixelFraction() == 1.0,
    "uniform offset 0.1: RMSE 0.1, PSNR 20 dB, max 25.5, all bad");

  // Bad input: errors, no crash.
  vtkNew<ErrorCounter> errors;
  compare->AddObserver(vtkCommand::ErrorEvent, errors);
  compare->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  compare->SetInputData(0, makeImage<vtkFloatArray>(5, 3, 3, 0.0));
  compare->Update();
  expect(errors->Count > 0 && errors->Last.find("differ in size") != std::string::npos,
    "different sizes: error");
  errors->Count = 0;
  errors->Last.clear();
  compare->SetInputData(0, makeImage<vtkFloatArray>(4, 3, 1, 0.0));
  compare->Update();
  expect(errors->Count > 0 && errors->Last.find("components") != std::string::npos,
    "one component: error");
  errors->Count = 0;
  errors->Last.clear();
  compare->SetInputData(0, makeImage<vtkUnsignedShortArray>(4, 3, 3, 0.0));
  compare->Update();
  expect(errors->Count > 0 && errors->Last.find("unsigned short") != std::string::npos,
    "unsigned short scalars: error");

  // The threshold (a filter of its own: the bad inputs above left an update extent behind): NaN
  // is refused (one error naming it, the threshold and the result unchanged); infinities clamp to
  // the bounds. Uniform offset 0.1 (25.5/255 in every channel) again.
  vtkNew<vtkHybridVolumeImageCompare> thresholds;
  vtkNew<ErrorCounter> thresholdErrors;
  thresholds->AddObserver(vtkCommand::ErrorEvent, thresholdErrors);
  thresholds->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, thresholdErrors);
  thresholds->SetInputData(0, grey);
  thresholds->SetInputData(1, white32);
  thresholds->SetBadPixelThreshold(20.0);
  thresholds->Update();
  expect(thresholds->GetBadPixelFraction() == 1.0, "threshold 20/255: every pixel off by 25.5 is bad");
  const vtkMTimeType before = thresholds->GetMTime();
  thresholds->SetBadPixelThreshold(std::numeric_limits<double>::quiet_NaN());
  expect(thresholdErrors->Count == 1 &&
      thresholdErrors->Last.find("SetBadPixelThreshold") != std::string::npos &&
      thresholdErrors->Last.find("not a number") != std::string::npos,
    "NaN threshold: one error naming the setting");
  expect(thresholds->GetBadPixelThreshold() == 20.0 && thresholds->GetMTime() == before,
    "NaN threshold: the threshold and the MTime unchanged");
  thresholds->Update();
  expect(thresholds->GetBadPixelFraction() == 1.0, "NaN threshold: the same bad-pixel fraction");
  thresholds->SetBadPixelThreshold(-std::numeric_limits<double>::infinity());
  expect(thresholds->GetBadPixelThreshold() == thresholds->GetBadPixelThresholdMinValue(),
    "-inf threshold: clamped to 0");
  thresholds->SetBadPixelThreshold(40.0);
  thresholds->Update();
  expect(thresholds->GetBadPixelFraction() == 0.0, "threshold 40/255: no pixel off by 25.5 is bad");
  thresholds->SetBadPixelThreshold(std::numeric_limits<double>::infinity());
  expect(thresholds->GetBadPixelThreshold() == thresholds->GetBadPixelThresholdMaxValue() &&
      thresholds->GetBadPixelThresholdMaxValue() == 255.0,
    "+inf threshold: clamped to 255");
  thresholds->Update();
  expect(thresholds->GetBadPixelFraction() == 0.0, "threshold 255/255: no bad pixel");
  expect(thresholdErrors->Count == 1, "infinite thresholds: no error");
  return failures == 0 ? 0 : 1;
}
