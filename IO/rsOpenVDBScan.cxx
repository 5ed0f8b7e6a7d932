/**
 * @file rsOpenVDBScan.cxx
 * @brief The structural scan of a .vdb file (rs::vdb::ScanBuffer, ScanFile;
 * declared in rsOpenVDBFile.h): a bounds-checked little-endian reader walks
 * the header, the file metadata and every grid descriptor without libopenvdb,
 * checking each length and offset against the file size, so that libopenvdb
 * (which trusts those numbers) only ever reads a file that passed it.
 *
 * Separate from rsOpenVDBFile.cxx because it is the untrusted-input boundary
 * (the fuzz target's first step) and uses nothing of libopenvdb but its
 * format constants; the loading and sampling code never calls into it except
 * through ScanFile. It needs no internal header: its entry points are public.
 */
#include "rsOpenVDBFile.h"

#include <openvdb/openvdb.h>

#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace rs
{
namespace vdb
{
namespace
{
// Structural limits of the scan (far above anything real; they bound loops).
constexpr std::uint32_t MinFileVersion = openvdb::OPENVDB_FILE_VERSION_SELECTIVE_COMPRESSION;
constexpr std::int32_t MaxMetadataEntries = 1 << 16;
constexpr std::int32_t MaxGrids = 1 << 16;
// Separator OpenVDB puts between a grid name and its duplicate counter.
const char UniqueNameSeparator = '\x1e';

/** A bounds-checked little-endian reader over a byte range. */
class Cursor
{
public:
  Cursor(const unsigned char* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  std::size_t Position() const { return this->Pos; }
  bool Seek(std::int64_t pos)
  {
    if (pos < 0 || static_cast<std::uint64_t>(pos) > this->Size)
    {
      return false;
    }
    this->Pos = static_cast<std::size_t>(pos);
    return true;
  }
  bool Bytes(void* out, std::size_t n)
  {
    if (n > this->Size - this->Pos)
    {
      return false;
    }
    std::memcpy(out, this->Data + this->Pos, n);
    this->Pos += n;
    return true;
  }
  bool Skip(std::size_t n)
  {
    if (n > this->Size - this->Pos)
    {
      return false;
    }
    this->Pos += n;
    return true;
  }
  template<typename T>
  bool Value(T& v)
  {
    return this->Bytes(&v, sizeof(T));
  }
  /** OpenVDB's string: a uint32 length, then the bytes. */
  bool String(std::string& s)
  {
    std::uint32_t n = 0;
    if (!this->Value(n) || n > this->Size - this->Pos)
    {
      return false;
    }
    s.assign(reinterpret_cast<const char*>(this->Data + this->Pos), n);
    this->Pos += n;
    return true;
  }

private:
  const unsigned char* Data;
  std::size_t Size;
  std::size_t Pos = 0;
};

/** A MetaMap: int32 count, then name, type name and (uint32 size, bytes) per entry. */
bool ScanMetaMap(Cursor& c, const char* where, std::string& error)
{
  std::int32_t count = 0;
  if (!c.Value(count) || count < 0 || count > MaxMetadataEntries)
  {
    error = std::string("corrupt metadata count in ") + where;
    return false;
  }
  for (std::int32_t i = 0; i < count; ++i)
  {
    std::string name, type;
    std::uint32_t bytes = 0;
    if (!c.String(name) || !c.String(type) || !c.Value(bytes) || !c.Skip(bytes))
    {
      error = std::string("truncated or corrupt metadata entry in ") + where;
      return false;
    }
  }
  return true;
}

std::string DisplayName(const std::string& unique)
{
  const std::size_t sep = unique.find(UniqueNameSeparator);
  if (sep == std::string::npos)
  {
    return unique;
  }
  return unique.substr(0, sep) + "[" + unique.substr(sep + 1) + "]";
}

std::string ValueTypeOfTree(const std::string& treeType)
{
  std::string t = treeType;
  const std::string half = "_HalfFloat";
  if (t.size() > half.size() && t.compare(t.size() - half.size(), half.size(), half) == 0)
  {
    t.resize(t.size() - half.size());
  }
  const std::string prefix = "Tree_";
  const std::string suffix = "_5_4_3";
  if (t.size() > prefix.size() + suffix.size() && t.compare(0, prefix.size(), prefix) == 0 &&
    t.compare(t.size() - suffix.size(), suffix.size(), suffix) == 0)
  {
    return t.substr(prefix.size(), t.size() - prefix.size() - suffix.size());
  }
  return t;
}
} // namespace

//------------------------------------------------------------------------------
int ComponentsOfType(const std::string& valueType)
{
  if (valueType == "float" || valueType == "double")
  {
    return 1;
  }
  if (valueType == "vec3s" || valueType == "vec3d")
  {
    return 3;
  }
  return 0;
}

//------------------------------------------------------------------------------
bool ScanBuffer(const unsigned char* data, std::size_t size, ScanResult& result, std::string& error)
{
  result = ScanResult();
  Cursor c(data, size);
  std::int64_t magic = 0;
  if (!c.Value(magic) || magic != openvdb::OPENVDB_MAGIC)
  {
    error = "not an OpenVDB file (bad magic number)";
    return false;
  }
  if (!c.Value(result.FileVersion) || result.FileVersion < MinFileVersion ||
    result.FileVersion > openvdb::OPENVDB_FILE_VERSION)
  {
    error = "unsupported OpenVDB file format version " + std::to_string(result.FileVersion) +
      " (supported: " + std::to_string(MinFileVersion) + " to " +
      std::to_string(openvdb::OPENVDB_FILE_VERSION) + ")";
    return false;
  }
  char hasGridOffsets = 0;
  if (!c.Value(result.LibraryMajor) || !c.Value(result.LibraryMinor) || !c.Value(hasGridOffsets))
  {
    error = "truncated OpenVDB header";
    return false;
  }
  if (hasGridOffsets != 1)
  {
    error = "OpenVDB file without grid offsets (a stream-format file) is not supported";
    return false;
  }
  if (result.FileVersion < openvdb::OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION && !c.Skip(1))
  {
    error = "truncated OpenVDB header";
    return false;
  }
  char uuid[36];
  if (!c.Bytes(uuid, sizeof(uuid)))
  {
    error = "truncated OpenVDB header";
    return false;
  }
  for (char ch : uuid)
  {
    if (!(std::isxdigit(static_cast<unsigned char>(ch)) || ch == '-'))
    {
      error = "corrupt OpenVDB header (bad UUID)";
      return false;
    }
  }
  if (!ScanMetaMap(c, "the file header", error))
  {
    return false;
  }
  std::int32_t gridCount = 0;
  if (!c.Value(gridCount) || gridCount < 0 || gridCount > MaxGrids)
  {
    error = "corrupt or truncated grid count";
    return false;
  }
  std::int64_t previousEnd = static_cast<std::int64_t>(c.Position());
  for (std::int32_t g = 0; g < gridCount; ++g)
  {
    GridSummary s;
    std::string unique, treeType, parent;
    if (!c.String(unique) || !c.String(treeType) || !c.String(parent) || !c.Value(s.GridPos) ||
      !c.Value(s.BlockPos) || !c.Value(s.EndPos))
    {
      error = "truncated or corrupt descriptor of grid " + std::to_string(g);
      return false;
    }
    const std::int64_t here = static_cast<std::int64_t>(c.Position());
    if (!(s.GridPos >= here && s.GridPos >= previousEnd && s.BlockPos > s.GridPos &&
          s.EndPos >= s.BlockPos && static_cast<std::uint64_t>(s.EndPos) <= size))
    {
      error = "grid '" + DisplayName(unique) + "' lies outside the file (offsets " +
        std::to_string(s.GridPos) + ".." + std::to_string(s.EndPos) + ", file size " +
        std::to_string(size) + "): truncated or corrupt file";
      return false;
    }
    // The grid's own compression flags and metadata, before its transform.
    Cursor gc(data, static_cast<std::size_t>(s.BlockPos));
    gc.Seek(s.GridPos);
    std::uint32_t compression = 0;
    const bool hasCompression =
      result.FileVersion >= openvdb::OPENVDB_FILE_VERSION_NODE_MASK_COMPRESSION;
    if ((hasCompression && !gc.Value(compression)) || !ScanMetaMap(gc, "a grid", error))
    {
      if (error.empty())
      {
        error = "truncated grid '" + DisplayName(unique) + "'";
      }
      error += " (grid '" + DisplayName(unique) + "')";
      return false;
    }
    s.Name = DisplayName(unique);
    s.UniqueName = unique;
    s.ValueType = ValueTypeOfTree(treeType);
    s.Components = ComponentsOfType(s.ValueType);
    result.Grids.push_back(s);
    previousEnd = s.EndPos;
    if (!c.Seek(s.EndPos))
    {
      error = "truncated file";
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool ScanFile(const std::string& path, ScanResult& result, std::string& error)
{
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in)
  {
    error = "cannot open '" + path + "'";
    return false;
  }
  const std::streamoff size = in.tellg();
  if (size <= 0)
  {
    error = "'" + path + "' is empty";
    return false;
  }
  // The scan reads only headers and metadata, but those are interleaved with
  // the grids' data, so the whole file is read (the grids are read anyway).
  std::vector<unsigned char> bytes;
  try
  {
    bytes.resize(static_cast<std::size_t>(size));
  }
  catch (const std::exception&)
  {
    error = "'" + path + "' is too large to read";
    return false;
  }
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), size))
  {
    error = "cannot read '" + path + "'";
    return false;
  }
  return ScanBuffer(bytes.data(), bytes.size(), result, error);
}

} // namespace vdb
} // namespace rs
