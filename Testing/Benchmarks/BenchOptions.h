// Command-line options shared by the SonicVolume benchmark executables: --sv_NAME=VALUE options
// are taken out of argv before Google Benchmark parses the rest.
#ifndef SonicVolume_BenchOptions_h
#define SonicVolume_BenchOptions_h

#include "vtkSMPTools.h"

#include <cstdlib>
#include <iostream>
#include <string>

namespace sonicbench
{
/// Removes --sv_NAME=VALUE from argv; returns true and sets value when found.
inline bool TakeOption(int& argc, char** argv, const std::string& name, std::string& value)
{
  const std::string prefix = "--sv_" + name + "=";
  bool found = false;
  int out = 1;
  for (int in = 1; in < argc; ++in)
  {
    const std::string arg = argv[in];
    if (arg.compare(0, prefix.size(), prefix) == 0)
    {
      value = arg.substr(prefix.size());
      found = true;
      continue;
    }
    argv[out++] = argv[in];
  }
  argc = out;
  return found;
}

/// --sv_smp_backend=B (vtkSMPTools::SetBackend) and --sv_threads=T (vtkSMPTools::Initialize);
/// false, with a message, for a backend this VTK does not have.
inline bool TakeSMPOptions(int& argc, char** argv)
{
  std::string value;
  if (TakeOption(argc, argv, "smp_backend", value) && !vtkSMPTools::SetBackend(value.c_str()))
  {
    std::cerr << "vtkSMPTools backend '" << value << "' is not available\n";
    return false;
  }
  int threads = 0;
  if (TakeOption(argc, argv, "threads", value))
  {
    threads = std::atoi(value.c_str());
  }
  vtkSMPTools::Initialize(threads);
  return true;
}
} // namespace sonicbench

#endif
