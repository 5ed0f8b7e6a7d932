/**
 * @file FuzzOpenVDBReader.cxx
 * @brief libFuzzer harness of the OpenVDB reader's core (IO/rsOpenVDBFile).
 *
 * The fuzz bytes are a .vdb file. rs::vdb::ScanBuffer must return without
 * crashing; when it accepts, the bytes are written to a temporary file and the
 * reader's path runs on it: File::Open, File::Load of every supported grid,
 * File::ComputeLattice with a small budget (4096 points) and File::Sample of
 * every grid. Every failure must be a returned error, never a crash, an
 * uncaught exception or a lattice above the budget. libopenvdb itself is not
 * instrumented (Debian's library): its crashes are seen, its coverage is not.
 *
 * Build and run: scripts/build-fuzzers.sh, then
 *   build-fuzz/FuzzOpenVDBReader -runs=100000 build-fuzz/corpus-vdb Testing/Fuzz/vdb-seeds
 */
#include "rsOpenVDBFile.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
constexpr std::int64_t MaxVoxels = 4096;

[[noreturn]] void Fail(const char* what)
{
  std::fprintf(stderr, "FuzzOpenVDBReader: %s\n", what);
  std::abort();
}

const std::string& TempFile()
{
  static const std::string path =
    "/tmp/rs-fuzz-openvdb-" + std::to_string(static_cast<long>(getpid())) + ".vdb";
  return path;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  rs::vdb::ScanResult scan;
  std::string error;
  if (!rs::vdb::ScanBuffer(data, size, scan, error))
  {
    if (error.empty())
    {
      Fail("ScanBuffer failed without a message");
    }
    return 0;
  }
  FILE* f = std::fopen(TempFile().c_str(), "wb");
  if (!f)
  {
    return 0;
  }
  std::fwrite(data, 1, size, f);
  std::fclose(f);

  rs::vdb::File file;
  if (!file.Open(TempFile(), error))
  {
    Fail("Open failed on bytes that ScanBuffer accepted");
  }
  std::vector<int> grids;
  for (std::size_t g = 0; g < file.GetGrids().size(); ++g)
  {
    if (file.GetGrids()[g].Components > 0)
    {
      grids.push_back(static_cast<int>(g));
    }
  }
  if (grids.empty() || !file.Load(grids, error))
  {
    return 0;
  }
  rs::vdb::LatticeRequest request;
  request.MaxVoxels = MaxVoxels;
  rs::vdb::Lattice lattice;
  rs::vdb::LatticeInfo info;
  if (!file.ComputeLattice(request, lattice, info, error))
  {
    return 0;
  }
  if (lattice.NumberOfPoints() < 1 || lattice.NumberOfPoints() > MaxVoxels)
  {
    Fail("lattice outside the budget");
  }
  for (std::size_t i = 0; i < grids.size(); ++i)
  {
    const int nc = file.GetGrids()[grids[i]].Components;
    std::vector<float> out(static_cast<std::size_t>(lattice.NumberOfPoints() * nc));
    file.Sample(static_cast<int>(i), lattice, info, out.data(), nc, error);
  }
  return 0;
}
