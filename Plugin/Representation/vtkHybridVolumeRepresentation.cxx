#include "vtkHybridVolumeRepresentation.h"

#include "vtkHybridVolumeMapper.h"
#include "vtkCommand.h"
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
  os << indent << "Kept statistics: total " << this->Kept.TotalTime << " s, pass 1 "
     << this->Kept.PassOneTime << " s, rays " << this->Kept.RayCastTime << " s, "
     << this->Kept.RaysCast << " rays, " << this->Kept.Samples << " samples\n";
  os << indent << "HybridVolumeMapper:\n";
  this->GetHybridVolumeMapper()->PrintSelf(os, indent.GetNextIndent());
}
