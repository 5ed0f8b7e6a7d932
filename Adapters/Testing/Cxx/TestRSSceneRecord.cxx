// vtkRSSceneRecord: the round trip of the scene through field data, and the
// refusals: no record, a record of another version, a truncated record, an
// old-style data set with the loose arrays, and an environment file that
// changed after it lit the scene.
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkRSSceneRecord.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

namespace
{
int failures = 0;

void Check(bool ok, const char* what)
{
  std::printf("%s %s\n", ok ? "ok  " : "FAIL", what);
  failures += ok ? 0 : 1;
}

bool Contains(const std::string& s, const char* part)
{
  return s.find(part) != std::string::npos;
}

vtkRSSceneRecord::Scene MakeScene()
{
  vtkRSSceneRecord::Scene s;
  rs::Light a, b;
  a.type = rs::Light::Type::Spot;
  a.position = glm::dvec3(1.5, -2.0, 3.25);
  a.focalPoint = glm::dvec3(0.1, 0.2, 0.3);
  a.color = glm::dvec3(1.0, 0.5, 0.25);
  a.intensity = 7.0;
  a.coneAngle = 12.5;
  b.type = rs::Light::Type::Point;
  s.Lights = { a, b };
  s.HavePlane = true;
  s.Plane.origin = glm::dvec3(0.0, 0.0, -1.0);
  s.Plane.normal = glm::dvec3(0.0, 0.0, 2.0);
  s.PlaneMap.origin = glm::dvec3(-4.0, -4.0, -1.0);
  s.PlaneMap.texel = 0.125;
  s.PlaneMap.nu = 2;
  s.PlaneMap.nv = 3;
  s.PlaneMap.irradiance = { 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18 };
  s.MaterialArrays = { "density", "absorb", "" };
  s.StepSize = 0.25;
  s.GradientSmoothing = 2.0;
  s.Environment = vtkRSSceneRecord::ENVIRONMENT_FILE;
  s.EnvironmentFileName = "sky.png";
  s.EnvironmentHash = 0x0123456789abcdefull;
  s.EnvironmentScale = 3.0;
  s.EnvironmentUp = glm::dvec3(0, 0, 1);
  s.EnvironmentRight = glm::dvec3(0, 1, 0);
  return s;
}

bool Same(const vtkRSSceneRecord::Scene& x, const vtkRSSceneRecord::Scene& y)
{
  bool same = x.Lights.size() == y.Lights.size();
  for (std::size_t i = 0; same && i < x.Lights.size(); ++i)
  {
    const rs::Light &a = x.Lights[i], &b = y.Lights[i];
    same = a.type == b.type && a.position == b.position && a.focalPoint == b.focalPoint &&
      a.color == b.color && a.intensity == b.intensity && a.coneAngle == b.coneAngle;
  }
  return same && x.HavePlane == y.HavePlane && x.Plane.origin == y.Plane.origin &&
    x.Plane.normal == y.Plane.normal && x.PlaneMap.origin == y.PlaneMap.origin &&
    x.PlaneMap.texel == y.PlaneMap.texel && x.PlaneMap.nu == y.PlaneMap.nu &&
    x.PlaneMap.nv == y.PlaneMap.nv && x.PlaneMap.irradiance == y.PlaneMap.irradiance &&
    x.MaterialArrays == y.MaterialArrays && x.StepSize == y.StepSize &&
    x.GradientSmoothing == y.GradientSmoothing && x.Environment == y.Environment &&
    x.EnvironmentFileName == y.EnvironmentFileName && x.EnvironmentHash == y.EnvironmentHash &&
    x.EnvironmentScale == y.EnvironmentScale && x.EnvironmentUp == y.EnvironmentUp &&
    x.EnvironmentRight == y.EnvironmentRight;
}

vtkUnsignedCharArray* RecordArray(vtkFieldData* fd)
{
  return vtkUnsignedCharArray::SafeDownCast(fd->GetAbstractArray(vtkRSSceneRecord::GetArrayName()));
}
}

int TestRSSceneRecord(int, char*[])
{
  // Round trip.
  vtkNew<vtkFieldData> fd;
  {
    vtkNew<vtkRSSceneRecord> writer;
    writer->GetScene() = MakeScene();
    writer->Write(fd);
    writer->Write(fd); // replaces, does not add
    Check(fd->GetNumberOfArrays() == 1, "the record is one field-data array");
    vtkNew<vtkRSSceneRecord> reader;
    Check(reader->Read(fd) && reader->GetLastError().empty(), "the record reads back");
    Check(Same(reader->GetScene(), MakeScene()), "every field survives the round trip");
  }

  // Another version is refused.
  {
    vtkNew<vtkFieldData> copy;
    copy->DeepCopy(fd);
    const std::uint32_t other = vtkRSSceneRecord::GetVersion() + 1;
    std::memcpy(RecordArray(copy)->GetPointer(8), &other, sizeof(other));
    vtkNew<vtkRSSceneRecord> reader;
    Check(!reader->Read(copy) &&
        Contains(reader->GetLastError(), ("version " + std::to_string(other)).c_str()) &&
        Contains(reader->GetLastError(),
          ("this plugin reads version " + std::to_string(vtkRSSceneRecord::GetVersion()))
            .c_str()) &&
        reader->GetScene().Lights.empty(),
      "a record of another version is refused with its version number");
  }

  // The material arrays are (key, name) pairs: a key the reader does not
  // know is skipped, and a field whose key is missing has no array.
  {
    vtkNew<vtkFieldData> withIndex;
    vtkNew<vtkRSSceneRecord> writer;
    writer->GetScene() = MakeScene();
    writer->GetScene().MaterialArrays = { "density", "absorb", "idx" };
    writer->Write(withIndex);
    vtkUnsignedCharArray* bytes = RecordArray(withIndex);
    // The pair ("n", "idx"): 64-bit lengths, then the characters.
    std::string pair(8 + 1 + 8 + 3, '\0');
    const std::uint64_t one = 1, three = 3;
    std::memcpy(&pair[0], &one, 8);
    pair[8] = 'n';
    std::memcpy(&pair[9], &three, 8);
    pair.replace(17, 3, "idx");
    const std::string record(reinterpret_cast<const char*>(bytes->GetPointer(0)),
      static_cast<std::size_t>(bytes->GetNumberOfTuples()));
    const std::size_t at = record.find(pair);
    Check(at != std::string::npos, "the record holds the pair (n, idx)");
    if (at != std::string::npos)
    {
      bytes->SetValue(static_cast<vtkIdType>(at + 8), 'x'); // the key becomes "x"
    }
    vtkNew<vtkRSSceneRecord> reader;
    const bool ok = reader->Read(withIndex);
    const rs::MaterialArrayNames expected{ { "density", "absorb", "" } };
    Check(ok && reader->GetScene().MaterialArrays == expected,
      "an unknown key is skipped and the field it no longer names has no array");
  }

  // A truncated record and a foreign array of the same name are refused.
  {
    vtkNew<vtkFieldData> copy;
    copy->DeepCopy(fd);
    RecordArray(copy)->SetNumberOfTuples(RecordArray(copy)->GetNumberOfTuples() - 5);
    vtkNew<vtkRSSceneRecord> reader;
    Check(!reader->Read(copy) && Contains(reader->GetLastError(), "truncated"),
      "a truncated record is refused");
    RecordArray(copy)->SetValue(0, 'X');
    Check(!reader->Read(copy) && Contains(reader->GetLastError(), "not a scene record"),
      "a foreign array is refused");
  }

  // No record: an old-style data set, or something else entirely.
  {
    vtkNew<vtkFieldData> old;
    vtkNew<vtkDoubleArray> lights;
    lights->SetName("Lights");
    lights->SetNumberOfComponents(12);
    lights->SetNumberOfTuples(1);
    lights->Fill(0.0);
    old->AddArray(lights);
    vtkNew<vtkStringArray> names;
    names->SetName("MaterialArrays");
    names->InsertNextValue("sigma_s");
    old->AddArray(names);
    vtkNew<vtkRSSceneRecord> reader;
    Check(!reader->Read(old) && Contains(reader->GetLastError(), "older version"),
      "an old-style data set with loose arrays is refused as such");
    vtkNew<vtkFieldData> empty;
    Check(!reader->Read(empty) && Contains(reader->GetLastError(), "RefractiveScatteringScene"),
      "a data set without a record is refused");
    Check(!reader->Read(nullptr), "no field data is refused");
  }

  // The environment file is checked by its hash.
  {
    const std::string name = "TestRSSceneRecord-environment.bin";
    {
      std::ofstream out(name, std::ios::binary);
      out << "not really an image";
    }
    std::uint64_t hash = 0;
    Check(vtkRSSceneRecord::HashFile(name, hash) && hash != 0, "a file hashes");
    vtkNew<vtkRSSceneRecord> record;
    record->GetScene().Environment = vtkRSSceneRecord::ENVIRONMENT_FILE;
    record->GetScene().EnvironmentFileName = name;
    record->GetScene().EnvironmentHash = hash + 1;
    rs::EnvironmentMap env;
    std::string error;
    Check(!record->ReadEnvironment(env, error) && Contains(error, "changed") && env.empty(),
      "a changed environment file is refused");
    record->GetScene().EnvironmentFileName = name + ".missing";
    Check(!record->ReadEnvironment(env, error) && Contains(error, "cannot be opened"),
      "a missing environment file is refused");
    std::remove(name.c_str());
  }
  return failures == 0 ? 0 : 1;
}
