#include "vtkRefractiveScatteringRepresentation.h"

#include "vtkActor2D.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPVInteractorStyle.h"
#include "vtkPVRenderView.h"
#include "vtkPropCollection.h"
#include "vtkRefractiveScatteringViewMapper.h"
#include "vtkRenderer.h"

vtkStandardNewMacro(vtkRefractiveScatteringRepresentation);

//------------------------------------------------------------------------------
vtkRefractiveScatteringRepresentation::vtkRefractiveScatteringRepresentation()
{
  this->Mapper = vtkSmartPointer<vtkRefractiveScatteringViewMapper>::New();
  this->Actor = vtkSmartPointer<vtkActor2D>::New();
  this->Actor->SetMapper(this->Mapper);
  vtkMath::UninitializeBounds(this->DataBounds);
}

//------------------------------------------------------------------------------
vtkRefractiveScatteringRepresentation::~vtkRefractiveScatteringRepresentation()
{
  this->UnwatchInteraction();
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringRepresentation::WatchInteraction(vtkView* view)
{
  vtkPVRenderView* rview = vtkPVRenderView::SafeDownCast(view);
  vtkObject* style = rview ? rview->GetInteractorStyle() : nullptr;
  if (style == this->Style.GetPointer())
  {
    return;
  }
  this->UnwatchInteraction();
  if (!style)
  {
    return;
  }
  vtkRefractiveScatteringViewMapper* mapper = this->Mapper;
  vtkNew<vtkCallbackCommand> start, end;
  start->SetClientData(mapper);
  start->SetCallback([](vtkObject*, unsigned long, void* mapper, void*)
    { static_cast<vtkRefractiveScatteringViewMapper*>(mapper)->SetInteracting(true); });
  end->SetClientData(mapper);
  end->SetCallback([](vtkObject*, unsigned long, void* mapper, void*)
    { static_cast<vtkRefractiveScatteringViewMapper*>(mapper)->SetInteracting(false); });
  this->StyleObservers[0] = style->AddObserver(vtkCommand::StartInteractionEvent, start);
  this->StyleObservers[1] = style->AddObserver(vtkCommand::EndInteractionEvent, end);
  this->Style = style;
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringRepresentation::UnwatchInteraction()
{
  if (vtkObject* style = this->Style.GetPointer())
  {
    style->RemoveObserver(this->StyleObservers[0]);
    style->RemoveObserver(this->StyleObservers[1]);
  }
  this->Style = nullptr;
  this->Mapper->SetInteracting(false);
}

//------------------------------------------------------------------------------
int vtkRefractiveScatteringRepresentation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkRefractiveScatteringRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMath::UninitializeBounds(this->DataBounds);
  this->Cache = vtkSmartPointer<vtkImageData>::New();
  if (inputVector[0]->GetNumberOfInformationObjects() == 1)
  {
    if (vtkImageData* input = vtkImageData::GetData(inputVector[0], 0))
    {
      this->Cache->ShallowCopy(input);
      if (input->GetNumberOfPoints() > 0)
      {
        input->GetBounds(this->DataBounds);
      }
    }
  }
  return this->Superclass::RequestData(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
int vtkRefractiveScatteringRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request_type, vtkInformation* inInfo, vtkInformation* outInfo)
{
  if (!this->Superclass::ProcessViewRequest(request_type, inInfo, outInfo))
  {
    return 0;
  }
  if (request_type == vtkPVView::REQUEST_UPDATE())
  {
    vtkPVRenderView::SetPiece(inInfo, this, this->Cache);
    vtkPVRenderView::SetGeometryBounds(inInfo, this, this->DataBounds);
  }
  else if (request_type == vtkPVView::REQUEST_RENDER())
  {
    this->Mapper->SetInputDataObject(vtkPVView::GetDeliveredPiece(inInfo, this));
    // The view may have switched its interactor style (2D / 3D mode).
    this->WatchInteraction(this->GetView());
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkRefractiveScatteringRepresentation::AddToView(vtkView* view)
{
  vtkPVRenderView* rview = vtkPVRenderView::SafeDownCast(view);
  if (rview)
  {
    // First among the renderer's props: the picture is drawn as a background
    // (no depth), under the other representations and the 3D widgets.
    vtkRenderer* renderer = rview->GetRenderer();
    renderer->AddViewProp(this->Actor);
    vtkPropCollection* props = renderer->GetViewProps();
    props->RemoveItem(this->Actor);
    if (props->GetNumberOfItems() > 0)
    {
      props->InsertItem(-1, this->Actor); // at the front
    }
    else
    {
      props->AddItem(this->Actor);
    }
    this->WatchInteraction(view);
    return this->Superclass::AddToView(view);
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkRefractiveScatteringRepresentation::RemoveFromView(vtkView* view)
{
  vtkPVRenderView* rview = vtkPVRenderView::SafeDownCast(view);
  if (rview)
  {
    rview->GetRenderer()->RemoveActor(this->Actor);
    this->UnwatchInteraction();
    return this->Superclass::RemoveFromView(view);
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringRepresentation::SetVisibility(bool val)
{
  this->Superclass::SetVisibility(val);
  this->Actor->SetVisibility(val ? 1 : 0);
}

//------------------------------------------------------------------------------
vtkRefractiveScatteringViewMapper* vtkRefractiveScatteringRepresentation::GetMapper()
{
  return this->Mapper;
}

//------------------------------------------------------------------------------
int vtkRefractiveScatteringRepresentation::GetNumberOfViewPasses()
{
  return this->Mapper->GetNumberOfViewPasses();
}

//------------------------------------------------------------------------------
int vtkRefractiveScatteringRepresentation::GetNumberOfToneMaps()
{
  return this->Mapper->GetNumberOfToneMaps();
}

//------------------------------------------------------------------------------
int vtkRefractiveScatteringRepresentation::GetAccumulatedSamples()
{
  return this->Mapper->GetAccumulatedSamples();
}

//------------------------------------------------------------------------------
int vtkRefractiveScatteringRepresentation::GetProgressivePending()
{
  return this->Mapper->GetProgressivePending() ? 1 : 0;
}

//------------------------------------------------------------------------------
int* vtkRefractiveScatteringRepresentation::GetLastImageSize()
{
  return this->Mapper->GetLastImageSize();
}

//------------------------------------------------------------------------------
double vtkRefractiveScatteringRepresentation::GetLastViewSeconds()
{
  return this->Mapper->GetLastViewSeconds();
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringRepresentation::SetImageScale(double scale)
{
  this->Mapper->SetImageScale(scale);
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringRepresentation::SetInteractiveImageScale(double scale)
{
  this->Mapper->SetInteractiveImageScale(scale);
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringRepresentation::SetSamplesPerPixel(int samples)
{
  this->Mapper->SetSamplesPerPixel(samples);
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringRepresentation::SetProgressiveSamples(int samples)
{
  this->Mapper->SetProgressiveSamples(samples);
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringRepresentation::SetAutoExposure(bool on)
{
  this->Mapper->SetAutoExposure(on);
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringRepresentation::SetExposure(double exposure)
{
  this->Mapper->SetExposure(exposure);
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringRepresentation::SetGroundPlaneAlbedo(double r, double g, double b)
{
  this->Mapper->SetGroundPlaneAlbedo(r, g, b);
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringRepresentation::SetCheckerboard(bool on)
{
  this->Mapper->SetCheckerboard(on);
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringRepresentation::SetCheckerSize(double size)
{
  this->Mapper->SetCheckerSize(size);
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringRepresentation::SetDevice(const char* device)
{
  this->Mapper->SetDevice(device);
}

//------------------------------------------------------------------------------
void vtkRefractiveScatteringRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mapper:\n";
  this->Mapper->PrintSelf(os, indent.GetNextIndent());
}
