#include "pqSonicParaViewCompat.h"

#include <QHelpEngine>
#include <QtGlobal>

// 5.13 moved the static colour helpers off vtkSMPVRepresentationProxy.
#if SONICVOLUME_PARAVIEW_AT_LEAST(5, 13)
#include "vtkSMColorMapEditorHelper.h"
using SonicColorHelpers = vtkSMColorMapEditorHelper;
#else
#include "vtkSMPVRepresentationProxy.h"
using SonicColorHelpers = vtkSMPVRepresentationProxy;
#endif

namespace pqSonicParaViewCompat
{
bool UsingScalarColoring(vtkSMProxy* representation)
{
  return representation && SonicColorHelpers::GetUsingScalarColoring(representation);
}

bool SetScalarColoring(vtkSMProxy* representation, const char* array, int association)
{
  return representation &&
    SonicColorHelpers::SetScalarColoring(representation, array, association);
}

bool SetScalarBarVisibility(vtkSMProxy* representation, vtkSMProxy* view, bool visible)
{
  return representation && view &&
    SonicColorHelpers::SetScalarBarVisibility(representation, view, visible);
}

void PrepareHelpEngineForRegistration(QHelpEngine* engine)
{
#if QT_VERSION >= QT_VERSION_CHECK(6, 0, 0)
  engine->setReadOnly(false);
  engine->setupData();
#else
  (void)engine;
#endif
}
}
