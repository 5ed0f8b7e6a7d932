#include "vtkRSFilterOutputs.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRSFilterScene.h"
#include "vtkRSSceneRecord.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>

namespace
{
vtkSmartPointer<vtkDoubleArray> FieldArray(const char* name, const glm::dvec3& v)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->InsertNextTuple3(v.x, v.y, v.z);
  return a;
}

vtkSmartPointer<vtkDoubleArray> FieldScalar(const char* name, double v)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->InsertNextValue(v);
  return a;
}

vtkSmartPointer<vtkFloatArray> PointArray(const char* name, const std::vector<float>& v)
{
  auto a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size() / 3));
  std::copy(v.begin(), v.end(), a->GetPointer(0));
  return a;
}

/** The light pass's counts, timings, energy budget and lattice state. */
void AddStatistics(vtkFieldData* fd, const rs::TransportResult& result)
{
  fd->AddArray(FieldScalar("RaysTraced", static_cast<double>(result.raysTraced)));
  fd->AddArray(FieldScalar("MarchingSteps", static_cast<double>(result.steps)));
  fd->AddArray(FieldScalar("MarchingChunks", static_cast<double>(result.chunks)));
  fd->AddArray(FieldScalar("RaySetupSeconds", result.raySetupSeconds));
  fd->AddArray(FieldScalar("InitSeconds", result.initSeconds));
  fd->AddArray(FieldScalar("MarchingSeconds", result.marchSeconds));
  fd->AddArray(FieldScalar("TransferSeconds", result.transferSeconds));
  fd->AddArray(FieldScalar("TotalSeconds", result.totalSeconds));
  fd->AddArray(FieldArray("PowerEntered", result.budget.entered));
  fd->AddArray(FieldArray("PowerScattered", result.budget.scattered));
  fd->AddArray(FieldArray("PowerAbsorbed", result.budget.absorbed));
  fd->AddArray(FieldArray("PowerEscaped", result.budget.escaped));
  fd->AddArray(FieldArray("PowerInFlight", result.budget.inFlight));
  fd->AddArray(FieldArray("PowerRouletteNet", result.budget.rouletteNet));
  fd->AddArray(FieldArray("PowerLatticeInjected", result.budget.latticeInjected));
  fd->AddArray(FieldArray("PowerLatticeAbsorbed", result.budget.latticeAbsorbed));
  fd->AddArray(FieldArray("PowerLatticeEscaped", result.budget.latticeEscaped));
  fd->AddArray(FieldArray("PowerInLattice", result.budget.latticeRemaining));
  fd->AddArray(FieldArray("PowerReemitted", result.budget.reemitted));
  fd->AddArray(FieldArray("PowerFloorReflected", result.budget.floorReflected));
  fd->AddArray(FieldArray("PowerDiffuseAbsorbed", result.budget.diffuseAbsorbed));
  fd->AddArray(FieldArray("PowerOnGroundPlane", result.plane.deposited));
  fd->AddArray(FieldScalar("LatticeIterations", static_cast<double>(result.lattice.iterations)));
  fd->AddArray(FieldScalar("LatticeRemainingFraction", result.lattice.remainingFraction));
  fd->AddArray(FieldScalar("LatticeConverged", result.lattice.converged ? 1.0 : 0.0));
  fd->AddArray(FieldScalar("LatticeErrorEstimate", result.lattice.errorEstimate));
  fd->AddArray(FieldScalar("LatticeExtrapolated", result.lattice.extrapolated ? 1.0 : 0.0));
  fd->AddArray(FieldScalar("DiffuseBounces", static_cast<double>(result.lattice.bounces)));
  fd->AddArray(FieldScalar("LatticeSeconds", result.lattice.seconds));
  fd->AddArray(FieldScalar("LatticeSites", static_cast<double>(result.lattice.sites)));
}

/**
 * The lights used, for scripts and the spreadsheet view (informational; the
 * representation reads the record): 12 numbers per light as
 * AddAdditionalLight(), the environment's lights included.
 */
void AddLightTable(vtkFieldData* fd, const vtkRSSceneRecord::Scene& scene)
{
  vtkNew<vtkDoubleArray> lightTable;
  lightTable->SetName("Lights");
  lightTable->SetNumberOfComponents(12);
  for (const auto& l : scene.Lights)
  {
    lightTable->InsertNextTuple(vtkRSFilterScene::LightRow(l).data());
  }
  fd->AddArray(lightTable);
}
}

//------------------------------------------------------------------------------
void vtkRSFilterOutputs::WriteVolume(vtkImageData* input, const rs::TransportResult& result,
  const std::vector<float>& irradiance, bool reused, const rs::ViewResult& view,
  const vtkRSSceneRecord* record, vtkImageData* output)
{
  output->CopyStructure(input);
  output->GetPointData()->PassData(input->GetPointData());
  output->GetCellData()->PassData(input->GetCellData());
  output->GetPointData()->AddArray(PointArray("Irradiance", irradiance));
  output->GetPointData()->AddArray(PointArray("DirectIrradiance", result.directIrradiance));
  output->GetPointData()->AddArray(PointArray("ScatteredIrradiance", result.scatteredIrradiance));

  vtkNew<vtkFieldData> fd;
  if (input->GetFieldData())
  {
    fd->ShallowCopy(input->GetFieldData());
  }
  fd->AddArray(FieldScalar("IrradianceReused", reused ? 1.0 : 0.0));
  AddStatistics(fd, result);
  fd->AddArray(FieldScalar("ViewSeconds", view.seconds));
  AddLightTable(fd, record->GetScene());
  vtkNew<vtkStringArray> device;
  device->SetName("Device");
  device->InsertNextValue(result.deviceName);
  fd->AddArray(device);
  // The lattice mode and schedule that ran (Automatic resolved for the device).
  vtkNew<vtkStringArray> lattice;
  lattice->SetName("LatticeMode");
  lattice->InsertNextValue(rs::LatticeModeName(result.latticeMode));
  fd->AddArray(lattice);
  vtkNew<vtkStringArray> schedule;
  schedule->SetName("Schedule");
  schedule->InsertNextValue(rs::ScheduleName(result.schedule));
  fd->AddArray(schedule);
  record->Write(fd);
  output->SetFieldData(fd);
  // Time-dependent inputs: the output carries the input's time.
  if (input->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(),
      input->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()));
  }
}

//------------------------------------------------------------------------------
void vtkRSFilterOutputs::WriteImage(const rs::ViewResult& view, const rs::Camera& camera,
  double exposure, bool reused, vtkImageData* image)
{
  const int W = camera.width, H = camera.height;
  image->SetExtent(0, W - 1, 0, H - 1, 0, 0);
  image->SetOrigin(0.0, 0.0, 0.0);
  image->SetSpacing(1.0, 1.0, 1.0);
  vtkSmartPointer<vtkFloatArray> radiance = PointArray("Radiance", view.radiance);
  vtkNew<vtkUnsignedCharArray> color;
  color->SetName("Color");
  color->SetNumberOfComponents(3);
  color->SetNumberOfTuples(static_cast<vtkIdType>(W) * H);
  rs::ToneMap(view.radiance, exposure, color->GetPointer(0));
  image->GetPointData()->AddArray(radiance);
  image->GetPointData()->AddArray(PointArray("Transmittance", view.transmittance));
  image->GetPointData()->SetScalars(color);
  vtkNew<vtkFieldData> ifd;
  ifd->AddArray(FieldScalar("IrradianceReused", reused ? 1.0 : 0.0));
  ifd->AddArray(FieldScalar("Exposure", exposure));
  ifd->AddArray(FieldScalar("ViewSeconds", view.seconds));
  ifd->AddArray(FieldScalar("ViewTotalSeconds", view.totalSeconds));
  ifd->AddArray(FieldScalar("ViewSteps", static_cast<double>(view.steps)));
  ifd->AddArray(FieldScalar(
    "PixelsPerSecond", view.seconds > 0.0 ? static_cast<double>(W) * H / view.seconds : 0.0));
  ifd->AddArray(FieldArray("CameraPosition", camera.position));
  ifd->AddArray(FieldArray("CameraFocalPoint", camera.focalPoint));
  image->SetFieldData(ifd);
}
