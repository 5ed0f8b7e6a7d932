// Malformed input never crashes the reader: every prefix of a valid file (in
// steps, and the last 24 bytes one by one) gives an error and an empty output;
// copies with random byte flips (fixed seed) give an error or a valid output
// within the budget; so do an empty file, a text file, a missing file and a
// header with a bad version. The valid file still reads afterwards.
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRSOpenVDBReader.h"

#include "rsOpenVDBTestUtilities.h"

#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/LevelSetUtil.h>

#include <fstream>
#include <iterator>
#include <random>
#include <vector>

namespace
{
void WriteBytes(const std::string& path, const std::vector<char>& bytes, std::size_t n)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(n));
}
} // namespace

int TestOpenVDBReaderCorrupt(int argc, char* argv[])
{
  rsvdbtest::Checker check;
  openvdb::initialize();
  auto sphere =
    openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(0.5f, openvdb::Vec3f(0.0f), 0.05f);
  openvdb::tools::sdfToFogVolume(*sphere);
  sphere->setName("density");
  auto color = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
  color->setName("Irradiance");
  color->setTransform(sphere->transform().copy());
  for (int i = -5; i <= 5; ++i)
  {
    color->tree().setValue(openvdb::Coord(i, 2 * i, 3), openvdb::Vec3s(1.0f, 0.5f, 0.25f));
  }
  const std::string validPath = rsvdbtest::TempPath(argc, argv, "corrupt-source.vdb");
  rsvdbtest::WriteGrids(validPath, { sphere, color });
  std::ifstream in(validPath, std::ios::binary);
  const std::vector<char> bytes(
    (std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t size = bytes.size();

  vtkNew<vtkRSOpenVDBReader> reader;
  vtkNew<rsvdbtest::MessageObserver> messages;
  messages->Watch(reader);
  const std::string path = rsvdbtest::TempPath(argc, argv, "corrupt.vdb");
  reader->SetFileName(path.c_str());
  auto readAs = [&](const std::vector<char>& b, std::size_t n)
  {
    WriteBytes(path, b, n);
    messages->Reset();
    reader->Modified();
    reader->Update();
    return messages->Errors > 0;
  };

  // 1. Prefixes.
  std::vector<std::size_t> lengths;
  for (std::size_t n = 0; n < size; n += std::max<std::size_t>(1, size / 60))
  {
    lengths.push_back(n);
  }
  for (std::size_t n = size > 24 ? size - 24 : 0; n < size; ++n)
  {
    lengths.push_back(n);
  }
  int prefixMissed = 0;
  for (std::size_t n : lengths)
  {
    const bool error = readAs(bytes, n);
    if (!error || reader->GetOutput()->GetNumberOfPoints() != 0)
    {
      ++prefixMissed;
      std::printf("prefix of %zu bytes read without error\n", n);
    }
  }
  check.Check(prefixMissed == 0, std::to_string(prefixMissed) + " truncated files read as valid");
  std::printf("truncation: %zu prefixes of a %zu-byte file, %d without error\n", lengths.size(),
    size, prefixMissed);

  // 2. Random byte flips, fixed seed.
  std::mt19937 rng(20240613);
  int flipsRejected = 0, flipsRead = 0, flipsBad = 0;
  const int copies = 120;
  for (int c = 0; c < copies; ++c)
  {
    std::vector<char> copy = bytes;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int f = 0; f < flips; ++f)
    {
      // Half of the flips hit the first 600 bytes (header, metadata, descriptors, topology).
      const std::size_t at = (rng() % 2) ? rng() % std::min<std::size_t>(600, size) : rng() % size;
      copy[at] = static_cast<char>(copy[at] ^ static_cast<char>(1 + rng() % 255));
    }
    if (readAs(copy, size))
    {
      ++flipsRejected;
      flipsBad += reader->GetOutput()->GetNumberOfPoints() != 0 ? 1 : 0;
    }
    else
    {
      ++flipsRead;
      flipsBad += reader->GetOutput()->GetNumberOfPoints() > reader->GetMaxVoxels() ? 1 : 0;
    }
  }
  check.Check(flipsBad == 0, std::to_string(flipsBad) + " corrupt copies gave a bad output");
  std::printf("byte flips: %d copies, %d rejected with an error, %d read (damaged data values), "
              "%d bad outputs\n",
    copies, flipsRejected, flipsRead, flipsBad);

  // 3. Other malformed files.
  const std::string text = "this is not an OpenVDB file, just some text\n";
  check.Check(readAs(std::vector<char>(text.begin(), text.end()), text.size()), "text file");
  check.Check(readAs(bytes, 0), "empty file");
  std::vector<char> badVersion = bytes;
  badVersion[8] = static_cast<char>(0xff);
  check.Check(readAs(badVersion, size), "bad version");
  check.Check(messages->LastError.find("version") != std::string::npos,
    "bad version: message " + messages->LastError);
  reader->SetFileName(rsvdbtest::TempPath(argc, argv, "does-not-exist.vdb").c_str());
  messages->Reset();
  reader->Update();
  check.Check(
    messages->Errors == 1 && reader->GetOutput()->GetNumberOfPoints() == 0, "missing file");
  check.Check(reader->CanReadFile(validPath.c_str()) == 1 && reader->CanReadFile(path.c_str()) == 0,
    "CanReadFile");

  // 4. The valid file still reads.
  reader->SetFileName(validPath.c_str());
  messages->Reset();
  reader->Update();
  check.Check(messages->Errors == 0 && reader->GetOutput()->GetNumberOfPoints() > 0 &&
      reader->GetOutput()->GetPointData()->GetArray("Irradiance"),
    "valid file after the corrupt ones: " + messages->LastError);
  return check.Failures == 0 ? 0 : 1;
}
