#include "SonicAllCoresScope.h"

#include "vtkSMPTools.h"

#include <cstdlib>
#include <cstring>

namespace sonicvolume
{
namespace adapter
{

AllCoresScope::AllCoresScope()
{
  const char* chosen = std::getenv("VTK_SMP_BACKEND_IN_USE");
  const char* current = vtkSMPTools::GetBackend();
  if ((chosen && *chosen) || !current || std::strcmp(current, "Sequential") != 0)
  {
    return; // the user's choice, or a parallel default (TBB, OpenMP, STDThread)
  }
  this->Switched = vtkSMPTools::SetBackend("STDThread");
}

AllCoresScope::~AllCoresScope()
{
  if (this->Switched)
  {
    vtkSMPTools::SetBackend("Sequential");
  }
}

} // namespace adapter
} // namespace sonicvolume
