#include "vtkAssignMaterialFilter.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <cmath>

vtkStandardNewMacro(vtkAssignMaterialFilter);

namespace
{
void SetFieldArray(vtkFieldData* fd, const char* name, const double* values, int comps)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfComponents(comps);
  array->SetNumberOfTuples(1);
  for (int c = 0; c < comps; ++c)
  {
    array->SetComponent(0, c, values[c]);
  }
  fd->RemoveArray(name);
  fd->AddArray(array);
}
}

//------------------------------------------------------------------------------
vtkAssignMaterialFilter::vtkAssignMaterialFilter()
  : RefractiveIndex(1.0)
  , NoiseAmplitude(0.0)
  , NoiseScale(1.0)
  , NoiseOctaves(4)
  , NoiseSeed(0)
  , UseTexture(false)
{
  for (int c = 0; c < 3; ++c)
  {
    this->Scattering[c] = 1.0;
    this->Absorption[c] = 0.1;
  }
}

//------------------------------------------------------------------------------
int vtkAssignMaterialFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("The input must be a vtkPolyData.");
    return 1;
  }
  output->Initialize();
  // VTK 9.2's pipeline leaves AbortExecute set after an abort; without this
  // every later execution would abort too.
  this->SetAbortExecute(0);
  for (int c = 0; c < 3; ++c)
  {
    if (!std::isfinite(this->Scattering[c]) || this->Scattering[c] < 0.0 ||
      !std::isfinite(this->Absorption[c]) || this->Absorption[c] < 0.0)
    {
      vtkErrorMacro("Scattering and Absorption must be finite and non-negative (got ("
        << this->Scattering[0] << ", " << this->Scattering[1] << ", " << this->Scattering[2]
        << ") and (" << this->Absorption[0] << ", " << this->Absorption[1] << ", "
        << this->Absorption[2] << ")).");
      return 1;
    }
  }
  if (!std::isfinite(this->RefractiveIndex) || !std::isfinite(this->NoiseAmplitude) ||
    !std::isfinite(this->NoiseScale))
  {
    vtkErrorMacro("RefractiveIndex, NoiseAmplitude and NoiseScale must be finite.");
    return 1;
  }
  output->ShallowCopy(input);
  // A field data of the output's own, so that the input's is never touched.
  vtkNew<vtkFieldData> fd;
  if (input->GetFieldData())
  {
    fd->ShallowCopy(input->GetFieldData());
  }
  SetFieldArray(fd, "sigma_s", this->Scattering, 3);
  SetFieldArray(fd, "sigma_a", this->Absorption, 3);
  SetFieldArray(fd, "n", &this->RefractiveIndex, 1);
  const double noise[4] = { this->NoiseAmplitude, this->NoiseScale,
    static_cast<double>(this->NoiseOctaves), static_cast<double>(this->NoiseSeed) };
  SetFieldArray(fd, "density_noise", noise, 4);
  const double texture = this->UseTexture ? 1.0 : 0.0;
  SetFieldArray(fd, "density_texture", &texture, 1);
  output->SetFieldData(fd);
  return 1;
}

//------------------------------------------------------------------------------
void vtkAssignMaterialFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scattering: (" << this->Scattering[0] << ", " << this->Scattering[1] << ", "
     << this->Scattering[2] << ")\n";
  os << indent << "Absorption: (" << this->Absorption[0] << ", " << this->Absorption[1] << ", "
     << this->Absorption[2] << ")\n";
  os << indent << "RefractiveIndex: " << this->RefractiveIndex << "\n";
  os << indent << "NoiseAmplitude: " << this->NoiseAmplitude << "\n";
  os << indent << "NoiseScale: " << this->NoiseScale << "\n";
  os << indent << "NoiseOctaves: " << this->NoiseOctaves << "\n";
  os << indent << "NoiseSeed: " << this->NoiseSeed << "\n";
  os << indent << "UseTexture: " << (this->UseTexture ? "On" : "Off") << "\n";
}
