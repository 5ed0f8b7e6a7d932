/**
 * @file rsScene.h
 * @brief Plain scene description shared by the core: the material grid and the lights.
 *
 * Part of the pure C++ core (no VTK, no OpenCL types). World units are the
 * units of the grid's origin and spacing; coefficients are per world unit.
 */
#ifndef rsScene_h
#define rsScene_h

#include <glm/glm.hpp>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace rs
{

/** A regular grid of point samples (VTK's vtkImageData without direction matrix). */
struct Grid
{
  std::array<int, 3> dims{ { 0, 0, 0 } };
  glm::dvec3 origin{ 0.0 };
  glm::dvec3 spacing{ 1.0 };

  std::size_t numberOfPoints() const
  {
    return static_cast<std::size_t>(this->dims[0]) * this->dims[1] * this->dims[2];
  }
  /** Lower and upper corners of the points' bounds: where the medium is. */
  glm::dvec3 lower() const { return this->origin; }
  glm::dvec3 upper() const
  {
    return this->origin +
      glm::dvec3(this->dims[0] - 1, this->dims[1] - 1, this->dims[2] - 1) * this->spacing;
  }
  /** The voxel length h: the smallest spacing. */
  double voxelSize() const
  {
    return glm::min(this->spacing.x, glm::min(this->spacing.y, this->spacing.z));
  }
};

/**
 * The material volume: per point sigma_s and sigma_a (3 floats, RGB, per world
 * unit) and the refractive index n (1 float; empty means n = 1 everywhere).
 * Point i is (x + dims[0] * (y + dims[1] * z)), as in VTK.
 */
struct MaterialVolume
{
  Grid grid;
  const float* sigma_s = nullptr;
  const float* sigma_a = nullptr;
  const float* n = nullptr;
};

/**
 * The material fields, in the order of MaterialFields. Their values are the
 * index of the array-name slot everywhere names are kept per field (the
 * filter's SetMaterialArrayName, MaterialArrayNames, the scene record).
 */
enum class MaterialField : int
{
  SigmaS = 0, //!< scattering coefficient sigma_s
  SigmaA = 1, //!< absorption coefficient sigma_a
  N = 2       //!< refractive index n
};
constexpr int MaterialFieldCount = 3;

/** How the Init pass hands a material field to the kernels. */
enum class FieldUpload : int
{
  PerVoxelLength, //!< a coefficient per world unit: one float4 per point, times h (per voxel
                  //!< length)
  AsIs,           //!< one float4 per point as given (RGB; a 1-component field fills all three)
  Index //!< the refractive index: its own smoothing and gradient in the Init pass (rsInit.cl)
};

/** What the adapters and the Init pass need to know of one material field. */
struct MaterialFieldInfo
{
  MaterialField field;
  const char* name;   //!< default array name; the field's key in the scene record
  const char* role;   //!< the field in messages, e.g. "Scattering (sigma_s)"
  int components;     //!< floats per point: 3 (RGB; a 1-component array fills all three) or 1
  bool required;      //!< absent or unnamed: an error; else the pointer stays null
  float neutral;      //!< the value where an optional field is absent
  FieldUpload upload; //!< its buffer on the device (rs::device::PreparedVolume)
  const float* MaterialVolume::*values; //!< where a volume keeps the field's values
};

/**
 * The one list of material fields, iterated by the array reader
 * (vtkRSMaterialArrays), the scene record and the filter's and representation's
 * array names, and by the Init pass, which uploads every PerVoxelLength and
 * AsIs field into a float4 buffer of its own. A new field is a member of
 * MaterialVolume and a row here; an optional field that is absent leaves its
 * pointer null, and its buffer holds the field's neutral value.
 */
inline constexpr std::array<MaterialFieldInfo, MaterialFieldCount> MaterialFields{ {
  { MaterialField::SigmaS, "sigma_s", "Scattering (sigma_s)", 3, true, 0.0f,
    FieldUpload::PerVoxelLength, &MaterialVolume::sigma_s },
  { MaterialField::SigmaA, "sigma_a", "Absorption (sigma_a)", 3, true, 0.0f,
    FieldUpload::PerVoxelLength, &MaterialVolume::sigma_a },
  { MaterialField::N, "n", "RefractiveIndex (n)", 1, false, 1.0f, FieldUpload::Index,
    &MaterialVolume::n },
} };

static_assert(
  []
  {
    for (int i = 0; i < MaterialFieldCount; ++i)
    {
      if (static_cast<int>(MaterialFields[i].field) != i)
      {
        return false;
      }
    }
    return true;
  }(),
  "MaterialFields lists the fields in the order of MaterialField");

/**
 * The plane of field `f` in the device's buffer of material fields: its
 * index among the fields with a float4 upload (PerVoxelLength, AsIs), in
 * table order; -1 for FieldUpload::Index. The kernels see the same numbers
 * as RS_FIELD_<NAME> (rs::device::CLContext generates them from this table).
 */
constexpr int MaterialFieldPlane(MaterialField f)
{
  int plane = 0;
  for (const MaterialFieldInfo& info : MaterialFields)
  {
    if (info.field == f)
    {
      return info.upload == FieldUpload::Index ? -1 : plane;
    }
    plane += info.upload == FieldUpload::Index ? 0 : 1;
  }
  return -1;
}

/** The number of planes in the device's buffer of material fields. */
constexpr int MaterialFieldPlanes()
{
  int planes = 0;
  for (const MaterialFieldInfo& info : MaterialFields)
  {
    planes += info.upload == FieldUpload::Index ? 0 : 1;
  }
  return planes;
}

/** Array names per material field (index: MaterialField); empty: none. */
using MaterialArrayNames = std::array<std::string, MaterialFieldCount>;

/** The default array name of every field (MaterialFieldInfo::name). */
inline MaterialArrayNames DefaultMaterialArrayNames()
{
  MaterialArrayNames names;
  for (const MaterialFieldInfo& f : MaterialFields)
  {
    names[static_cast<int>(f.field)] = f.name;
  }
  return names;
}

/** A light in physical units. */
struct Light
{
  /**
   * The values are the light's code everywhere a type is stored as a number:
   * the AdditionalLights rows, the scene record on port 0 and the kernels'
   * rs_light_type (Device/Kernels/rsDeviceTypes.h, checked there).
   */
  enum class Type
  {
    Directional = 0, //!< irradiance E = color * intensity (W / world unit^2) across the beam
    Point = 1,       //!< radiant intensity I = color * intensity (W / sr)
    Spot = 2         //!< a point light restricted to a hard-edged cone
  };
  static constexpr int TypeCount = 3;

  /** The type's code (see Type). */
  static constexpr int Code(Type t) { return static_cast<int>(t); }
  /** The type of a code; a code outside [0, TypeCount) gives Directional. */
  static constexpr Type FromCode(int code)
  {
    return code > 0 && code < TypeCount ? static_cast<Type>(code) : Type::Directional;
  }
  Type type = Type::Directional;
  glm::dvec3 position{ 0.0, 0.0, 1.0 };
  glm::dvec3 focalPoint{ 0.0 };
  glm::dvec3 color{ 1.0 };
  double intensity = 1.0;
  double coneAngle = 30.0; //!< half-angle in degrees, as vtkLight's ConeAngle (Spot only)

  /** Per-channel strength: color * intensity. */
  glm::dvec3 strength() const { return this->color * this->intensity; }
};

/** Light rays ready for marching, in world units. */
struct RaySet
{
  std::vector<glm::dvec3> origins;
  std::vector<glm::dvec3> directions; //!< unit vectors
  std::vector<glm::dvec3> powers;     //!< W per channel

  std::size_t size() const { return this->origins.size(); }
  void append(const RaySet& other);
};

/**
 * Point values from cell values on a grid of `dims` points: each point takes
 * the mean of the (up to 8) cells that share it. `cell(id, c)` returns
 * component c of cell id (x fastest); `out` gets comps floats per point.
 */
template<typename CellValue>
void CellsToPoints(
  const std::array<int, 3>& dims, int comps, CellValue cell, std::vector<float>& out)
{
  const std::size_t np = static_cast<std::size_t>(dims[0]) * dims[1] * dims[2];
  std::vector<double> sum(np * comps, 0.0);
  std::vector<int> count(np, 0);
  for (int k = 0; k < dims[2] - 1; ++k)
  {
    for (int j = 0; j < dims[1] - 1; ++j)
    {
      for (int i = 0; i < dims[0] - 1; ++i)
      {
        const std::size_t id = i + static_cast<std::size_t>(dims[0] - 1) * (j + (dims[1] - 1) * k);
        for (int corner = 0; corner < 8; ++corner)
        {
          const std::size_t p = (i + (corner & 1)) +
            static_cast<std::size_t>(dims[0]) *
              ((j + ((corner >> 1) & 1)) + dims[1] * (k + (corner >> 2)));
          for (int c = 0; c < comps; ++c)
          {
            sum[p * comps + c] += cell(id, c);
          }
          ++count[p];
        }
      }
    }
  }
  out.assign(np * comps, 0.0f);
  for (std::size_t p = 0; p < np; ++p)
  {
    for (int c = 0; c < comps; ++c)
    {
      out[p * comps + c] = static_cast<float>(sum[p * comps + c] / (count[p] > 0 ? count[p] : 1));
    }
  }
}

}

#endif
