// The built-in example scene, from C++: a scattering sphere and a Luneburg
// gradient-index lens under a directional light. Writes the irradiance volume
// as .vti (binary inline data, which Debian's ParaView 5.11 can read back).
//
//   RefractiveScatteringExample [output.vti] [points per axis]
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkRefractiveScatteringFilter.h"
#include "vtkStringArray.h"
#include "vtkXMLImageDataWriter.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char* argv[])
{
  const std::string path = argc > 1 ? argv[1] : "irradiance.vti";
  const int n = argc > 2 ? std::atoi(argv[2]) : 64;
  if (n < 8)
  {
    std::fprintf(stderr, "points per axis must be at least 8\n");
    return 1;
  }

  // Material volume over [-1, 1]^3 (world units).
  vtkNew<vtkImageData> volume;
  volume->SetDimensions(n, n, n);
  const double h = 2.0 / (n - 1);
  volume->SetSpacing(h, h, h);
  volume->SetOrigin(-1.0, -1.0, -1.0);
  vtkNew<vtkFloatArray> sigmaS, sigmaA, index;
  sigmaS->SetName("sigma_s");
  sigmaA->SetName("sigma_a");
  index->SetName("n");
  sigmaS->SetNumberOfComponents(3);
  sigmaA->SetNumberOfComponents(3);
  sigmaS->SetNumberOfTuples(volume->GetNumberOfPoints());
  sigmaA->SetNumberOfTuples(volume->GetNumberOfPoints());
  index->SetNumberOfTuples(volume->GetNumberOfPoints());
  const double R = 0.4;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const vtkIdType id = i + static_cast<vtkIdType>(n) * (j + static_cast<vtkIdType>(n) * k);
        const double x = -1.0 + i * h, y = -1.0 + j * h, z = -1.0 + k * h;
        // A milky sphere (optical radius 3.2 in red, 1.6 in blue) at x = -0.45.
        const double r1 = std::sqrt((x + 0.45) * (x + 0.45) + y * y + z * z);
        // A Luneburg lens, n = sqrt(2 - (r/R)^2), at x = +0.45: parallel light
        // focuses on its far surface. Slightly scattering so its beam shows.
        const double r2 = std::sqrt((x - 0.45) * (x - 0.45) + y * y + z * z);
        float ss[3] = { 0, 0, 0 }, sa[3] = { 0, 0, 0 }, nn = 1.0f;
        if (r1 <= R)
        {
          ss[0] = 8.0f;
          ss[1] = 6.0f;
          ss[2] = 4.0f;
          sa[0] = sa[1] = sa[2] = 0.5f;
        }
        if (r2 <= R)
        {
          ss[0] = ss[1] = ss[2] = 0.2f;
          nn = static_cast<float>(std::sqrt(2.0 - (r2 / R) * (r2 / R)));
        }
        sigmaS->SetTypedTuple(id, ss);
        sigmaA->SetTypedTuple(id, sa);
        index->SetValue(id, nn);
      }
    }
  }
  volume->GetPointData()->AddArray(sigmaS);
  volume->GetPointData()->AddArray(sigmaA);
  volume->GetPointData()->AddArray(index);

  // Sunlight from +z: E = 1 W per square world unit.
  vtkNew<vtkLight> sun;
  sun->SetPositional(false);
  sun->SetPosition(0.0, 0.0, 3.0);
  sun->SetFocalPoint(0.0, 0.0, 0.0);
  sun->SetColor(1.0, 1.0, 1.0);
  sun->SetIntensity(1.0);

  vtkNew<vtkRefractiveScatteringFilter> filter;
  filter->SetInputData(volume);
  filter->KeyLightOff();
  filter->AddLight(sun);
  // The view pass: a 512 x 512 image from the default oblique camera.
  filter->SetImageSize(512, 512);
  filter->Update();
  vtkImageData* out = filter->GetOutput();
  if (!out->GetPointData()->GetArray("Irradiance"))
  {
    std::fprintf(stderr, "the filter failed (see the error above)\n");
    return 1;
  }

  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(out);
  writer->SetFileName(path.c_str());
  writer->SetDataModeToBinary(); // inline: see README (appended mode and ParaView 5.11)
  if (!writer->Write())
  {
    std::fprintf(stderr, "could not write %s\n", path.c_str());
    return 1;
  }

  // The rendered image (port 1) as PNG, next to the volume.
  vtkImageData* picture = vtkImageData::SafeDownCast(filter->GetOutputDataObject(1));
  const std::string png = path.substr(0, path.rfind('.')) + ".png";
  vtkNew<vtkPNGWriter> pngWriter;
  pngWriter->SetInputData(picture);
  pngWriter->SetFileName(png.c_str());
  pngWriter->Write();
  std::printf("view pass %.3f s (%.0f pixels/s); wrote the image to %s\n",
    picture->GetFieldData()->GetArray("ViewSeconds")->GetTuple1(0),
    picture->GetFieldData()->GetArray("PixelsPerSecond")->GetTuple1(0), png.c_str());

  vtkFieldData* fd = out->GetFieldData();
  auto v3 = [fd](const char* name) { return fd->GetArray(name)->GetTuple3(0); };
  const double* entered = v3("PowerEntered");
  std::printf("device: %s\n",
    vtkStringArray::SafeDownCast(fd->GetAbstractArray("Device"))->GetValue(0).c_str());
  std::printf("grid %d^3, rays %.0f, steps %.0f, marching %.3f s, transfer %.3f s, total %.3f s\n",
    n, fd->GetArray("RaysTraced")->GetTuple1(0), fd->GetArray("MarchingSteps")->GetTuple1(0),
    fd->GetArray("MarchingSeconds")->GetTuple1(0), fd->GetArray("TransferSeconds")->GetTuple1(0),
    fd->GetArray("TotalSeconds")->GetTuple1(0));
  std::printf("power entered (R,G,B) W: %.5f %.5f %.5f\n", entered[0], entered[1], entered[2]);
  std::printf("wrote the irradiance volume to %s\n", path.c_str());
  return 0;
}
