#include "vtkHybridVolumeRepresentation.h"

#include "vtkHybridVolumeMapper.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkPVLODVolume.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkVolumeProperty.h"
#include "vtkUnsignedCharArray.h"
#include "vtkObjectFactory.h"
#include "vtkPVRenderView.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

vtkStandardNewMacro(vtkHybridVolumeRepresentation);

//------------------------------------------------------------------------------
vtkHybridVolumeRepresentation::vtkHybridVolumeRepresentation()
{
  // The superclass made a vtkMultiBlockVolumeMapper; everything it forwards to "the volume
  // mapper" (array selection, scalar mode, blend mode, cropping) now reaches this one.
  this->VolumeMapper = vtkSmartPointer<vtkHybridVolumeMapper>::New();
}

//------------------------------------------------------------------------------
vtkHybridVolumeRepresentation::~vtkHybridVolumeRepresentation()
{
  if (this->ObservedRenderer)
  {
    this->ObservedRenderer->RemoveObserver(this->RendererObserver);
  }
}

//------------------------------------------------------------------------------
bool vtkHybridVolumeRepresentation::AddToView(vtkView* view)
{
  if (!this->Superclass::AddToView(view))
  {
    return false;
  }
  vtkPVRenderView* rview = vtkPVRenderView::SafeDownCast(view);
  if (rview && rview->GetRenderer() && !this->ObservedRenderer)
  {
    this->ObservedRenderer = rview->GetRenderer();
    this->RendererObserver = this->ObservedRenderer->AddObserver(
      vtkCommand::EndEvent, this, &vtkHybridVolumeRepresentation::KeepStatistics);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkHybridVolumeRepresentation::RemoveFromView(vtkView* view)
{
  vtkPVRenderView* rview = vtkPVRenderView::SafeDownCast(view);
  if (rview && rview->GetRenderWindow())
  {
    // The mapper's textures, buffers and framebuffer belong to this window's context: freed now,
    // while it exists (a mapper that outlives the view, held by a script, would otherwise free
    // them in a context destroyed with the window: GLXBadContext at exit).
    this->VolumeMapper->ReleaseGraphicsResources(rview->GetRenderWindow());
  }
  if (rview && this->ObservedRenderer == rview->GetRenderer())
  {
    this->ObservedRenderer->RemoveObserver(this->RendererObserver);
    this->ObservedRenderer = nullptr;
  }
  return this->Superclass::RemoveFromView(view);
}

//------------------------------------------------------------------------------
void vtkHybridVolumeRepresentation::KeepStatistics()
{
  vtkHybridVolumeMapper* mapper = this->GetHybridVolumeMapper();
  if (mapper->GetLastFrameReused() || !(mapper->GetLastTotalTime() > 0.0))
  {
    return; // a frame shown again, or one in which the volume was not drawn
  }
  Statistics& s = this->Kept;
  s.PassOneTime = mapper->GetLastPassOneTime();
  s.ReadBackTime = mapper->GetLastReadBackTime();
  s.RayCastTime = mapper->GetLastRayCastTime();
  s.DisplayTime = mapper->GetLastDisplayTime();
  s.TotalTime = mapper->GetLastTotalTime();
  s.SampleDistance = mapper->GetLastSampleDistance();
  s.RaysCast = static_cast<double>(mapper->GetLastRaysCast());
  s.Samples = static_cast<double>(mapper->GetLastSamples());
  s.SamplesPerRay = mapper->GetLastSamplesPerRay();
  s.BricksLeapt = static_cast<double>(mapper->GetLastBricksLeapt());
  s.FrameWasPreview = mapper->GetLastFrameWasPreview();
}

//------------------------------------------------------------------------------
vtkHybridVolumeMapper* vtkHybridVolumeRepresentation::GetHybridVolumeMapper()
{
  return static_cast<vtkHybridVolumeMapper*>(this->VolumeMapper.GetPointer());
}

//------------------------------------------------------------------------------
void vtkHybridVolumeRepresentation::UpdateMapperParameters()
{
  // Array, scalar mode, cropping planes, the actor's mapper and visibility (hidden until a
  // colour array is chosen), the property's component mode.
  this->Superclass::UpdateMapperParameters();
  // The colour map's vector mode (Magnitude or a component of an array of several), handed to
  // the mapper as the superclass hands it to vtkSmartVolumeMapper for "Volume": for independent
  // components (Map Scalars without Multi Components Mapping), else component 0 (the dependent
  // components as they are).
  vtkHybridVolumeMapper* mapper = this->GetHybridVolumeMapper();
  vtkColorTransferFunction* colors = this->Property->GetRGBTransferFunction(0);
  const bool independent = this->Property->GetIndependentComponents() != 0 && colors;
  mapper->SetVectorMode(
    independent ? colors->GetVectorMode() : static_cast<int>(vtkHybridVolumeMapper::COMPONENT));
  mapper->SetVectorComponent(independent ? colors->GetVectorComponent() : 0);
  if (!this->HasPiece)
  {
    // A process without data (more processes than pieces) draws nothing: no error, no image.
    this->Actor->SetVisibility(false);
  }
}

//------------------------------------------------------------------------------
int vtkHybridVolumeRepresentation::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestUpdateExtent(request, inputVector, outputVector))
  {
    return 0;
  }
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    for (int port = 0; port < this->GetNumberOfInputPorts(); ++port)
    {
      for (int i = 0; i < inputVector[port]->GetNumberOfInformationObjects(); ++i)
      {
        inputVector[port]->GetInformationObject(i)->Set(
          vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), this->GhostLevels);
      }
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkHybridVolumeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestData(request, inputVector, outputVector))
  {
    return 0;
  }
  vtkHybridVolumeMapper* mapper = this->GetHybridVolumeMapper();
  const int empty[6] = { 0, -1, 0, -1, 0, -1 };
  mapper->SetPieceExtent(empty);
  mapper->SetWholeExtent(empty);
  this->HasPiece = false;
  vtkImageData* input = inputVector[0]->GetNumberOfInformationObjects() == 1
    ? vtkImageData::GetData(inputVector[0], 0)
    : nullptr;
  vtkImageData* cropped = vtkImageData::SafeDownCast(this->Cache);
  if (!input || !cropped)
  {
    return 1;
  }
  int owned[6];
  cropped->GetExtent(owned);
  const int* full = input->GetExtent();
  this->HasPiece = owned[0] < owned[1] && owned[2] < owned[3] && owned[4] < owned[5];
  // A piece made of ghost cells only (more processes than the data has cells to share along the
  // split) keeps its whole extent through the superclass's cropping: it owns nothing.
  if (auto* ghosts = vtkUnsignedCharArray::SafeDownCast(
        input->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName())))
  {
    bool owns = false;
    for (vtkIdType c = 0, n = ghosts->GetNumberOfTuples(); c < n && !owns; ++c)
    {
      owns = ghosts->GetValue(c) == 0;
    }
    this->HasPiece = this->HasPiece && owns;
  }
  if (!std::equal(owned, owned + 6, full))
  {
    // The ghost layer cropped away by the superclass: the mapper gets it back, and integrates
    // only the piece's own part.
    vtkNew<vtkImageData> withGhosts;
    withGhosts->ShallowCopy(input);
    if (this->UseSeparateOpacityArray)
    {
      this->AppendOpacityComponent(withGhosts);
    }
    this->VolumeMapper->SetInputData(withGhosts);
    this->Cache = withGhosts.GetPointer();
    mapper->SetPieceExtent(owned);
  }
  if (this->WholeExtent[0] <= this->WholeExtent[1] && this->WholeExtent[2] <= this->WholeExtent[3] &&
    this->WholeExtent[4] <= this->WholeExtent[5])
  {
    mapper->SetWholeExtent(this->WholeExtent);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkHybridVolumeRepresentation::SetHybridVolumeSampleDistance(double distance)
{
  this->GetHybridVolumeMapper()->SetSampleDistance(distance);
}

void vtkHybridVolumeRepresentation::SetHybridVolumePassOneMode(int mode)
{
  this->GetHybridVolumeMapper()->SetPassOneMode(mode);
}

void vtkHybridVolumeRepresentation::SetHybridVolumeUsePassOneBounds(int use)
{
  this->GetHybridVolumeMapper()->SetUsePassOneBounds(use);
}

void vtkHybridVolumeRepresentation::SetHybridVolumeEarlyRayTerminationOpacity(double opacity)
{
  this->GetHybridVolumeMapper()->SetEarlyRayTerminationOpacity(opacity);
}

void vtkHybridVolumeRepresentation::SetHybridVolumeRefinementThreshold(double threshold)
{
  this->GetHybridVolumeMapper()->SetRefinementThreshold(threshold);
}

void vtkHybridVolumeRepresentation::SetHybridVolumeShadingPointsPerStep(int points)
{
  this->GetHybridVolumeMapper()->SetShadingPointsPerStep(points);
}

void vtkHybridVolumeRepresentation::SetHybridVolumeTailOpacity(double opacity)
{
  this->GetHybridVolumeMapper()->SetTailOpacity(opacity);
}

void vtkHybridVolumeRepresentation::SetHybridVolumeInteractiveMode(int mode)
{
  this->GetHybridVolumeMapper()->SetInteractiveMode(mode);
}

void vtkHybridVolumeRepresentation::SetHybridVolumeInteractiveUpdateRate(double rate)
{
  this->GetHybridVolumeMapper()->SetInteractiveUpdateRate(rate);
}

void vtkHybridVolumeRepresentation::SetHybridVolumeNumberOfThreads(int threads)
{
  this->GetHybridVolumeMapper()->SetNumberOfThreads(threads);
}

void vtkHybridVolumeRepresentation::SetHybridVolumeBrickSize(int size)
{
  this->GetHybridVolumeMapper()->SetBrickSize(size);
}

void vtkHybridVolumeRepresentation::SetHybridVolumeUseEmptySpaceLeaping(int use)
{
  this->GetHybridVolumeMapper()->SetUseEmptySpaceLeaping(use);
}

void vtkHybridVolumeRepresentation::SetHybridVolumeUseCellLeaping(int use)
{
  this->GetHybridVolumeMapper()->SetUseCellLeaping(use);
}

//------------------------------------------------------------------------------
double vtkHybridVolumeRepresentation::GetHybridVolumeLastPassOneTime()
{
  return this->Kept.PassOneTime;
}

double vtkHybridVolumeRepresentation::GetHybridVolumeLastReadBackTime()
{
  return this->Kept.ReadBackTime;
}

double vtkHybridVolumeRepresentation::GetHybridVolumeLastRayCastTime()
{
  return this->Kept.RayCastTime;
}

double vtkHybridVolumeRepresentation::GetHybridVolumeLastDisplayTime()
{
  return this->Kept.DisplayTime;
}

double vtkHybridVolumeRepresentation::GetHybridVolumeLastTotalTime()
{
  return this->Kept.TotalTime;
}

double vtkHybridVolumeRepresentation::GetHybridVolumeLastSampleDistance()
{
  return this->Kept.SampleDistance;
}

double vtkHybridVolumeRepresentation::GetHybridVolumeLastRaysCast()
{
  return this->Kept.RaysCast;
}

double vtkHybridVolumeRepresentation::GetHybridVolumeLastSamples()
{
  return this->Kept.Samples;
}

double vtkHybridVolumeRepresentation::GetHybridVolumeLastSamplesPerRay()
{
  return this->Kept.SamplesPerRay;
}

double vtkHybridVolumeRepresentation::GetHybridVolumeLastBricksLeapt()
{
  return this->Kept.BricksLeapt;
}

int vtkHybridVolumeRepresentation::GetHybridVolumeLastFrameWasPreview()
{
  return this->Kept.FrameWasPreview;
}

int vtkHybridVolumeRepresentation::GetHybridVolumeLastFrameReused()
{
  return this->GetHybridVolumeMapper()->GetLastFrameReused();
}

//------------------------------------------------------------------------------
void vtkHybridVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GhostLevels: " << this->GhostLevels << "\n";
  os << indent << "Kept statistics: total " << this->Kept.TotalTime << " s, pass 1 "
     << this->Kept.PassOneTime << " s, rays " << this->Kept.RayCastTime << " s, "
     << this->Kept.RaysCast << " rays, " << this->Kept.Samples << " samples\n";
  os << indent << "HybridVolumeMapper:\n";
  this->GetHybridVolumeMapper()->PrintSelf(os, indent.GetNextIndent());
}
