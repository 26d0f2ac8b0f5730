// Test helper shared by the VTK-level tests: collects the error and warning messages a filter
// emits (observe vtkCommand::ErrorEvent and WarningEvent), so tests can assert that bad input
// gives a clear message.
#ifndef SonicMessageLog_h
#define SonicMessageLog_h

#include "vtkCommand.h"

#include <string>
#include <vector>

class SonicMessageLog : public vtkCommand
{
public:
  static SonicMessageLog* New() { return new SonicMessageLog; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string text = data ? static_cast<const char*>(data) : "";
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(text);
  }
  /// Observes both events of `object`.
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
  bool HasError(const std::string& part) const { return Contains(this->Errors, part); }
  bool HasWarning(const std::string& part) const { return Contains(this->Warnings, part); }
  /// Every message, for a failing assertion's output.
  std::string All() const
  {
    std::string s;
    for (const auto& e : this->Errors)
      s += "error: " + e + "\n";
    for (const auto& w : this->Warnings)
      s += "warning: " + w + "\n";
    return s;
  }
  std::vector<std::string> Errors, Warnings;

private:
  static bool Contains(const std::vector<std::string>& all, const std::string& part)
  {
    for (const auto& s : all)
      if (s.find(part) != std::string::npos)
        return true;
    return false;
  }
};

#endif
