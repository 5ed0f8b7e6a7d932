/**
 * @file rsOpenVDBTestUtilities.h
 * @brief Helpers of the OpenVDB reader/writer tests: failure reporting, an
 * error/warning observer that keeps expected messages out of the test output,
 * and the creation of test files with the OpenVDB library.
 */
#ifndef rsOpenVDBTestUtilities_h
#define rsOpenVDBTestUtilities_h

#include "vtkCommand.h"
#include "vtkObject.h"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace rsvdbtest
{
/** Counts failed checks; prints "ERROR: " (which fails the ctest) only on failure. */
struct Checker
{
  int Failures = 0;
  bool Check(bool ok, const std::string& what)
  {
    if (!ok)
    {
      std::printf("ERROR: %s\n", what.c_str());
      ++this->Failures;
    }
    return ok;
  }
};

/** Records ErrorEvent and WarningEvent messages instead of printing them. */
class MessageObserver : public vtkCommand
{
public:
  static MessageObserver* New() { return new MessageObserver; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    // Keep only the message after "vtkClass (0x...): ", on one line, so that
    // printing it does not look like a failure ("ERROR: " fails the ctest).
    std::string text = data ? static_cast<const char*>(data) : "";
    const std::size_t colon = text.find("): ");
    if (colon != std::string::npos)
    {
      text = text.substr(colon + 3);
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    {
      text.pop_back();
    }
    if (event == vtkCommand::ErrorEvent)
    {
      ++this->Errors;
      this->LastError = text;
    }
    else
    {
      ++this->Warnings;
      this->LastWarning = text;
    }
  }
  void Watch(vtkObject* o)
  {
    o->AddObserver(vtkCommand::ErrorEvent, this);
    o->AddObserver(vtkCommand::WarningEvent, this);
  }
  void Reset()
  {
    this->Errors = this->Warnings = 0;
    this->LastError.clear();
    this->LastWarning.clear();
  }
  int Errors = 0;
  int Warnings = 0;
  std::string LastError, LastWarning;
};

inline void WriteGrids(const std::string& path, const openvdb::GridPtrVec& grids)
{
  openvdb::initialize();
  openvdb::io::File file(path);
  file.write(grids);
  file.close();
}

inline std::string TempPath(int argc, char* argv[], const std::string& name)
{
  std::string dir = ".";
  for (int i = 1; i + 1 < argc; ++i)
  {
    if (std::string(argv[i]) == "-T")
    {
      dir = argv[i + 1];
    }
  }
  return dir + "/" + name;
}

inline bool Near(double a, double b, double tol)
{
  return std::abs(a - b) <= tol * std::max(1.0, std::max(std::abs(a), std::abs(b)));
}
} // namespace rsvdbtest

#endif
