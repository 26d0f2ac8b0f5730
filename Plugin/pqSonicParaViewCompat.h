#ifndef pqSonicParaViewCompat_h
#define pqSonicParaViewCompat_h
/**
 * The one place where the dock meets a ParaView API that differs between the versions
 * SonicVolume supports (ParaView 5.11 with Qt 5, 5.13 with Qt 6; written to need no change on
 * 6.x). Everything else in Plugin/ calls ParaView and Qt directly; a new difference gets a
 * function here, keyed on ParaView's own version macro, never an #if in a panel.
 *
 * The colour-map helpers: ParaView 5.11 has them as static members of
 * vtkSMPVRepresentationProxy; 5.13 moved them to vtkSMColorMapEditorHelper (removing the
 * statics), which 6.x keeps. The functions below take any representation proxy (a non-PV
 * representation is a no-op that returns false, as ParaView's own helpers do).
 */

#include "vtkPVVersion.h"

/// ParaView's own version macros, compared as major.minor. (PARAVIEW_VERSION_CHECK would do,
/// but 5.11's PARAVIEW_VERSION_NUMBER names macros that 5.11 does not define.)
#define SONICVOLUME_PARAVIEW_AT_LEAST(major, minor)                                               \
  (PARAVIEW_VERSION_MAJOR > (major) ||                                                           \
    (PARAVIEW_VERSION_MAJOR == (major) && PARAVIEW_VERSION_MINOR >= (minor)))

class QHelpEngine;
class vtkSMProxy;

namespace pqSonicParaViewCompat
{
/// True if the representation colours by an array ("ColorArrayName" not empty).
bool UsingScalarColoring(vtkSMProxy* representation);

/// Colour the representation by `array` (nullptr: solid colour) of the given association
/// (vtkDataObject::POINT, CELL, ...), creating its transfer functions as ParaView does.
bool SetScalarColoring(vtkSMProxy* representation, const char* array, int association);

/// Show or hide the representation's colour legend in `view`.
bool SetScalarBarVisibility(vtkSMProxy* representation, vtkSMProxy* view, bool visible);

/// Make ParaView's help engine accept a registerDocumentation(). ParaView 5.13 with Qt 6 leaves
/// its engine read-only (Qt 6's default), and a read-only engine registers nothing, silently:
/// there it is made writable and set up again. Qt 5's engine (ParaView 5.11) has no read-only
/// mode: nothing to do.
void PrepareHelpEngineForRegistration(QHelpEngine* engine);
}

#endif
