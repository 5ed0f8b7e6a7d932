#include "vtkRSSceneRecord.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

vtkStandardNewMacro(vtkRSSceneRecord);

namespace
{
// The record's first bytes; the version follows as a 32-bit integer.
constexpr char Tag[8] = { 'R', 'S', 'S', 'C', 'E', 'N', 'E', '\0' };
constexpr std::uint32_t LayoutVersion = 2;
// Written in the host's byte order; a reader of the other order sees a wrong mark.
constexpr std::uint32_t ByteOrderMark = 0x01020304u;

/** Appends plain values to a byte buffer. */
struct Writer
{
  std::vector<unsigned char> Bytes;

  template<typename T>
  void Put(const T& v)
  {
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    this->Bytes.insert(this->Bytes.end(), p, p + sizeof(T));
  }
  void Put(const glm::dvec3& v)
  {
    this->Put(v.x);
    this->Put(v.y);
    this->Put(v.z);
  }
  void Put(const std::string& s)
  {
    this->Put(static_cast<std::uint64_t>(s.size()));
    this->Bytes.insert(this->Bytes.end(), s.begin(), s.end());
  }
  void Put(const std::vector<float>& v)
  {
    this->Put(static_cast<std::uint64_t>(v.size()));
    const auto* p = reinterpret_cast<const unsigned char*>(v.data());
    this->Bytes.insert(this->Bytes.end(), p, p + v.size() * sizeof(float));
  }
};

/** Reads plain values back; Ok turns false at the first read past the end. */
struct Reader
{
  const unsigned char* Data;
  std::size_t Size;
  std::size_t At = 0;
  bool Ok = true;

  bool Take(void* out, std::size_t n)
  {
    if (!this->Ok || n > this->Size - this->At)
    {
      this->Ok = false;
      return false;
    }
    std::memcpy(out, this->Data + this->At, n);
    this->At += n;
    return true;
  }
  template<typename T>
  void Get(T& v)
  {
    this->Take(&v, sizeof(T));
  }
  void Get(glm::dvec3& v)
  {
    this->Get(v.x);
    this->Get(v.y);
    this->Get(v.z);
  }
  void Get(std::string& s)
  {
    std::uint64_t n = 0;
    this->Get(n);
    if (this->Ok && n <= this->Size - this->At)
    {
      s.assign(reinterpret_cast<const char*>(this->Data + this->At), n);
      this->At += n;
    }
    else
    {
      this->Ok = false;
    }
  }
  void Get(std::vector<float>& v)
  {
    std::uint64_t n = 0;
    this->Get(n);
    if (this->Ok && n <= (this->Size - this->At) / sizeof(float))
    {
      v.resize(n);
      this->Take(v.data(), n * sizeof(float));
    }
    else
    {
      this->Ok = false;
    }
  }
};

/** The light types as stored: rs::Light::Code (0 directional, 1 point, 2 spot). */
std::int32_t LightCode(rs::Light::Type type)
{
  return rs::Light::Code(type);
}

/** Inverse sRGB transfer curve. */
double LinearFromSRGB(double c)
{
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
}

//------------------------------------------------------------------------------
vtkRSSceneRecord::vtkRSSceneRecord() = default;

//------------------------------------------------------------------------------
vtkRSSceneRecord::~vtkRSSceneRecord() = default;

//------------------------------------------------------------------------------
const char* vtkRSSceneRecord::GetArrayName()
{
  return "RefractiveScatteringScene";
}

//------------------------------------------------------------------------------
int vtkRSSceneRecord::GetVersion()
{
  return static_cast<int>(LayoutVersion);
}

//------------------------------------------------------------------------------
void vtkRSSceneRecord::Write(vtkFieldData* fd) const
{
  const Scene& s = this->Data;
  Writer w;
  w.Bytes.insert(w.Bytes.end(), Tag, Tag + sizeof(Tag));
  w.Put(LayoutVersion);
  w.Put(ByteOrderMark);
  w.Put(static_cast<std::uint64_t>(s.Lights.size()));
  for (const rs::Light& l : s.Lights)
  {
    w.Put(LightCode(l.type));
    w.Put(l.position);
    w.Put(l.focalPoint);
    w.Put(l.color);
    w.Put(l.intensity);
    w.Put(l.coneAngle);
  }
  w.Put(static_cast<std::int32_t>(s.HavePlane ? 1 : 0));
  if (s.HavePlane)
  {
    w.Put(s.Plane.origin);
    w.Put(s.Plane.normal);
    w.Put(s.PlaneMap.origin);
    w.Put(s.PlaneMap.texel);
    w.Put(static_cast<std::int32_t>(s.PlaneMap.nu));
    w.Put(static_cast<std::int32_t>(s.PlaneMap.nv));
    w.Put(s.PlaneMap.irradiance);
  }
  w.Put(static_cast<std::int32_t>(rs::MaterialFieldCount));
  for (const rs::MaterialFieldInfo& f : rs::MaterialFields)
  {
    w.Put(std::string(f.name));
    w.Put(s.MaterialArrays[static_cast<int>(f.field)]);
  }
  w.Put(s.StepSize);
  w.Put(s.GradientSmoothing);
  w.Put(static_cast<std::int32_t>(s.Environment));
  w.Put(s.EnvironmentFileName);
  w.Put(s.EnvironmentHash);
  w.Put(s.EnvironmentScale);
  w.Put(s.EnvironmentUp);
  w.Put(s.EnvironmentRight);

  vtkNew<vtkUnsignedCharArray> array;
  array->SetName(GetArrayName());
  array->SetNumberOfTuples(static_cast<vtkIdType>(w.Bytes.size()));
  std::copy(w.Bytes.begin(), w.Bytes.end(), array->GetPointer(0));
  fd->RemoveArray(GetArrayName());
  fd->AddArray(array);
}

//------------------------------------------------------------------------------
bool vtkRSSceneRecord::Read(vtkFieldData* fd)
{
  this->Data = Scene();
  this->LastError.clear();
  const std::string rerun =
    "; run the Refractive Scattering filter again with this version of the plugin";
  vtkUnsignedCharArray* array =
    fd ? vtkUnsignedCharArray::SafeDownCast(fd->GetAbstractArray(GetArrayName())) : nullptr;
  if (!array)
  {
    const bool old = fd && fd->GetAbstractArray("Lights") && fd->GetAbstractArray("MaterialArrays");
    this->LastError = old
      ? std::string("the input was written by an older version of the plugin (loose field arrays "
                    "'Lights', 'MaterialArrays', ... and no '") +
        GetArrayName() + "' record)" + rerun
      : std::string("the input has no field data '") + GetArrayName() +
        "': it is not an output of the Refractive Scattering filter";
    return false;
  }
  Reader r{ array->GetPointer(0),
    static_cast<std::size_t>(array->GetNumberOfTuples()) * array->GetNumberOfComponents() };
  char tag[sizeof(Tag)] = {};
  std::uint32_t version = 0, mark = 0;
  r.Take(tag, sizeof(tag));
  r.Get(version);
  r.Get(mark);
  if (!r.Ok || std::memcmp(tag, Tag, sizeof(Tag)) != 0 || mark != ByteOrderMark)
  {
    this->LastError = std::string("the field data '") + GetArrayName() +
      "' is not a scene record of this plugin (or was written with the other byte order)" + rerun;
    return false;
  }
  if (version != LayoutVersion)
  {
    this->LastError = std::string("the scene record has version ") + std::to_string(version) +
      "; this plugin reads version " + std::to_string(LayoutVersion) + rerun;
    return false;
  }
  Scene s;
  std::uint64_t nLights = 0;
  r.Get(nLights);
  for (std::uint64_t i = 0; r.Ok && i < nLights; ++i)
  {
    rs::Light l;
    std::int32_t code = 0;
    r.Get(code);
    l.type = rs::Light::FromCode(code);
    r.Get(l.position);
    r.Get(l.focalPoint);
    r.Get(l.color);
    r.Get(l.intensity);
    r.Get(l.coneAngle);
    s.Lights.push_back(l);
  }
  std::int32_t havePlane = 0, environment = 0;
  r.Get(havePlane);
  s.HavePlane = havePlane != 0;
  if (s.HavePlane)
  {
    std::int32_t nu = 0, nv = 0;
    s.Plane.enabled = true;
    r.Get(s.Plane.origin);
    r.Get(s.Plane.normal);
    r.Get(s.PlaneMap.origin);
    r.Get(s.PlaneMap.texel);
    r.Get(nu);
    r.Get(nv);
    s.PlaneMap.nu = nu;
    s.PlaneMap.nv = nv;
    r.Get(s.PlaneMap.irradiance);
    if (r.Ok &&
      (nu < 0 || nv < 0 || s.PlaneMap.irradiance.size() != 3 * static_cast<std::size_t>(nu) * nv))
    {
      this->LastError = "the scene record's ground-plane map does not match its size";
      return false;
    }
  }
  // (key, name) pairs: a field the record does not name has no array; a
  // key this version does not know is skipped.
  std::int32_t nFields = 0;
  r.Get(nFields);
  s.MaterialArrays = rs::MaterialArrayNames();
  for (std::int32_t i = 0; r.Ok && i < nFields; ++i)
  {
    std::string key, name;
    r.Get(key);
    r.Get(name);
    for (const rs::MaterialFieldInfo& f : rs::MaterialFields)
    {
      if (key == f.name)
      {
        s.MaterialArrays[static_cast<int>(f.field)] = name;
      }
    }
  }
  r.Get(s.StepSize);
  r.Get(s.GradientSmoothing);
  r.Get(environment);
  s.Environment = environment;
  r.Get(s.EnvironmentFileName);
  r.Get(s.EnvironmentHash);
  r.Get(s.EnvironmentScale);
  r.Get(s.EnvironmentUp);
  r.Get(s.EnvironmentRight);
  if (!r.Ok)
  {
    this->LastError = std::string("the scene record '") + GetArrayName() + "' is truncated";
    return false;
  }
  this->Data = s;
  return true;
}

//------------------------------------------------------------------------------
bool vtkRSSceneRecord::HashFile(const std::string& fileName, std::uint64_t& hash)
{
  std::ifstream in(fileName, std::ios::binary);
  if (!in)
  {
    return false;
  }
  hash = 1469598103934665603ull; // FNV-1a offset basis
  char buffer[1 << 16];
  while (in.read(buffer, sizeof(buffer)) || in.gcount() > 0)
  {
    for (std::streamsize i = 0; i < in.gcount(); ++i)
    {
      hash ^= static_cast<unsigned char>(buffer[i]);
      hash *= 1099511628211ull; // FNV prime
    }
  }
  return !in.bad();
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> vtkRSSceneRecord::ReadImageFile(
  const std::string& fileName, std::string& error)
{
  vtkSmartPointer<vtkImageReader2> reader;
  reader.TakeReference(vtkImageReader2Factory::CreateImageReader2(fileName.c_str()));
  if (!reader)
  {
    error = "cannot read the environment map '" + fileName + "': no image reader for it";
    return nullptr;
  }
  reader->SetFileName(fileName.c_str());
  reader->Update();
  vtkSmartPointer<vtkImageData> image = reader->GetOutput();
  if (reader->GetErrorCode() != 0 || !image || image->GetNumberOfPoints() == 0)
  {
    error = "cannot read the environment map '" + fileName + "'";
    return nullptr;
  }
  return image;
}

//------------------------------------------------------------------------------
bool vtkRSSceneRecord::EnvironmentFromImage(
  vtkImageData* image, double scale, rs::EnvironmentMap& env, std::string& error)
{
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars && image->GetPointData()->GetNumberOfArrays() > 0)
  {
    scalars = image->GetPointData()->GetArray(0);
  }
  if (!scalars || dims[0] < 1 || dims[1] < 1 || dims[2] != 1)
  {
    error = "the environment map must be a 2D image with point scalars";
    return false;
  }
  const int nc = scalars->GetNumberOfComponents();
  if (nc != 1 && nc != 3 && nc != 4)
  {
    error = "the environment map's scalars must have 1, 3 or 4 components";
    return false;
  }
  const bool integer = scalars->GetDataType() != VTK_FLOAT && scalars->GetDataType() != VTK_DOUBLE;
  const double range = integer ? scalars->GetDataTypeMax() : 1.0;
  env.width = dims[0];
  env.height = dims[1];
  env.radiance.resize(3 * static_cast<std::size_t>(dims[0]) * dims[1]);
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      double v = scalars->GetComponent(i, nc == 1 ? 0 : c);
      if (integer)
      {
        v = LinearFromSRGB(std::min(std::max(v / range, 0.0), 1.0));
      }
      v *= scale;
      if (!(v >= 0.0 && v <= 1e30))
      {
        error = "the environment map holds a negative or non-finite radiance";
        return false;
      }
      env.radiance[3 * i + c] = static_cast<float>(v);
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkRSSceneRecord::ReadEnvironment(rs::EnvironmentMap& env, std::string& error) const
{
  const Scene& s = this->Data;
  env = rs::EnvironmentMap();
  if (s.Environment != ENVIRONMENT_FILE)
  {
    error = "the scene has no environment file";
    return false;
  }
  std::uint64_t hash = 0;
  if (!HashFile(s.EnvironmentFileName, hash))
  {
    error = "the environment map '" + s.EnvironmentFileName +
      "' that lit this scene cannot be opened any more";
    return false;
  }
  if (hash != s.EnvironmentHash)
  {
    error = "the environment map '" + s.EnvironmentFileName +
      "' changed since it lit this scene; run the Refractive Scattering filter again";
    return false;
  }
  vtkSmartPointer<vtkImageData> image = ReadImageFile(s.EnvironmentFileName, error);
  if (!image || !EnvironmentFromImage(image, s.EnvironmentScale, env, error))
  {
    env = rs::EnvironmentMap();
    return false;
  }
  env.up = s.EnvironmentUp;
  env.right = s.EnvironmentRight;
  return true;
}

//------------------------------------------------------------------------------
void vtkRSSceneRecord::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const Scene& s = this->Data;
  os << indent << "Version: " << GetVersion() << "\n";
  os << indent << "Lights: " << s.Lights.size() << "\n";
  os << indent << "GroundPlane: " << (s.HavePlane ? "yes" : "no") << "\n";
  os << indent << "MaterialArrays:";
  for (const std::string& name : s.MaterialArrays)
  {
    os << " '" << name << "'";
  }
  os << "\n";
  os << indent << "StepSize: " << s.StepSize << "\n";
  os << indent << "GradientSmoothing: " << s.GradientSmoothing << "\n";
  os << indent << "Environment: "
     << (s.Environment == ENVIRONMENT_FILE          ? s.EnvironmentFileName
            : s.Environment == ENVIRONMENT_PIPELINE ? std::string("(pipeline input)")
                                                    : std::string("(none)"))
     << "\n";
  os << indent << "LastError: " << (this->LastError.empty() ? "(none)" : this->LastError) << "\n";
}
