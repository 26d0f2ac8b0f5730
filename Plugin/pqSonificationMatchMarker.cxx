#include "pqSonificationMatchMarker.h"

#include "pqRenderView.h"

#include "vtkActor.h"
#include "vtkCubeSource.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSMRenderViewProxy.h"

#include <algorithm>
#include <cmath>

pqSonificationMatchMarker::pqSonificationMatchMarker(QObject* parent)
  : QObject(parent)
{
  this->Box = vtkCubeSource::New();
  auto* mapper = vtkPolyDataMapper::New();
  mapper->SetInputConnection(this->Box->GetOutputPort());
  this->Actor = vtkActor::New();
  this->Actor->SetMapper(mapper);
  mapper->Delete();
  // Yellow, as the playback cursor: the colour of "this one" in the dock, with dark edges so
  // the box reads as a box against the field.
  vtkProperty* property = this->Actor->GetProperty();
  property->SetColor(1.0, 0.85, 0.1);
  property->SetEdgeVisibility(true);
  property->SetEdgeColor(0.15, 0.1, 0.0);
  property->SetLineWidth(2.0);
  this->Actor->PickableOff();
}

pqSonificationMatchMarker::~pqSonificationMatchMarker()
{
  this->hide();
  this->Actor->Delete();
  this->Box->Delete();
}

void pqSonificationMatchMarker::show(pqRenderView* view, const double a[3], const double b[3], double pad)
{
  if (view != this->View)
  {
    this->hide();
    this->View = view;
  }
  if (!view)
  {
    return;
  }
  double box[6];
  for (int c = 0; c < 3; ++c)
  {
    box[2 * c] = std::min(a[c], b[c]) - pad;
    box[2 * c + 1] = std::max(a[c], b[c]) + pad;
  }
  this->Box->SetBounds(box);
  vtkRenderer* renderer = view->getRenderViewProxy()->GetRenderer();
  if (!renderer->HasViewProp(this->Actor))
  {
    renderer->AddActor(this->Actor);
  }
  view->render();
}

void pqSonificationMatchMarker::hide()
{
  if (this->View)
  {
    vtkRenderer* renderer = this->View->getRenderViewProxy()->GetRenderer();
    if (renderer->HasViewProp(this->Actor))
    {
      renderer->RemoveActor(this->Actor);
      this->View->render();
    }
  }
  this->View = nullptr;
}

bool pqSonificationMatchMarker::isShown() const
{
  return this->View && this->View->getRenderViewProxy()->GetRenderer()->HasViewProp(this->Actor);
}

void pqSonificationMatchMarker::contextBounds(
  const double a[3], const double b[3], const double data[6], double out[6])
{
  double side = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    side = std::max(side, data[2 * c + 1] - data[2 * c]);
  }
  for (int c = 0; c < 3; ++c)
  {
    const double centre = 0.5 * (a[c] + b[c]);
    const double half = std::max(0.5 * std::fabs(b[c] - a[c]), 0.25 * side);
    out[2 * c] = centre - half;
    out[2 * c + 1] = centre + half;
  }
}
