// Private to the SonicVolume::Filters module: the filters' loops on every core.
#ifndef SonicAllCoresScope_h
#define SonicAllCoresScope_h

namespace sonicvolume
{
namespace adapter
{

/// While it lives, vtkSMPTools runs on every core: Debian's VTK defaults to the Sequential
/// backend (one thread) although its STDThread backend is built in. The backend becomes
/// STDThread only where the default is Sequential and the user has not chosen one with
/// VTK_SMP_BACKEND_IN_USE; the previous backend is restored on exit, so other ParaView filters
/// keep theirs. VTK_SMP_MAX_THREADS still bounds the thread count.
class AllCoresScope
{
public:
  AllCoresScope();
  ~AllCoresScope();
  AllCoresScope(const AllCoresScope&) = delete;
  AllCoresScope& operator=(const AllCoresScope&) = delete;

private:
  bool Switched = false;
};

} // namespace adapter
} // namespace sonicvolume

#endif
