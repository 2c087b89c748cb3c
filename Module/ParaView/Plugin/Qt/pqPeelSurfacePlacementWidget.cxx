#include "pqPeelSurfacePlacementWidget.h"

#include "pqDoubleLineEdit.h"
#include "pqKeySequences.h"
#include "pqModalShortcut.h"
#include "pqRenderView.h"
#include "pqRepresentation.h"
#include "pqShortcutDecorator.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSMPropertyGroup.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMRenderViewProxy.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSmartPointer.h"

#include <QGridLayout>
#include <QKeyEvent>
#include <QLabel>

#include <cstring>

namespace
{
// True where the proxy property holds the proxy.
bool Holds(vtkSMProxy* owner, const char* name, vtkSMProxy* proxy)
{
  if (!owner->GetProperty(name))
  {
    return false;
  }
  vtkSMPropertyHelper helper(owner, name);
  for (unsigned int i = 0; i < helper.GetNumberOfElements(); ++i)
  {
    if (helper.GetAsProxy(i) == proxy)
    {
      return true;
    }
  }
  return false;
}
}

//------------------------------------------------------------------------------
pqPeelSurfacePlacementWidget::pqPeelSurfacePlacementWidget(
  vtkSMProxy* peel, vtkSMPropertyGroup* group, QWidget* parent)
  : Superclass(peel, parent)
{
  this->setShowLabel(false);
  auto* layout = new QGridLayout(this);
  layout->setMargin(0);
  const char* functions[2] = { "SurfacePoint", "Normal" };
  const char* labels[2] = { "Surface Point", "Normal" };
  for (int row = 0; row < 2; ++row)
  {
    layout->addWidget(new QLabel(tr(labels[row]), this), row, 0);
    vtkSMProperty* property = group->GetProperty(functions[row]);
    for (int i = 0; i < 3; ++i)
    {
      auto* edit = new pqDoubleLineEdit(this);
      edit->setObjectName(QString("%1%2").arg(functions[row]).arg(i));
      layout->addWidget(edit, row, 1 + i);
      if (property)
      {
        this->addPropertyLink(edit, "text2", SIGNAL(textChangedAndEditingFinished()), property, i);
      }
    }
  }
  auto* hint = new QLabel(
    tr("Press P over the render view to place the peel on the surface under the cursor."), this);
  hint->setWordWrap(true);
  layout->addWidget(hint, 2, 0, 1, 4);
  this->Status = new QLabel(this);
  this->Status->setObjectName("Status");
  this->Status->setWordWrap(true);
  layout->addWidget(this->Status, 3, 0, 1, 4);

  // As pqPointPickingHelper does: a modal shortcut, active while this
  // widget's frame is (the decorator marks it).
  auto* decorator = new pqShortcutDecorator(this);
  this->Shortcut =
    pqKeySequences::instance().addModalShortcut(QKeySequence(tr("P")), nullptr, this);
  decorator->addShortcut(this->Shortcut);
  this->connect(this->Shortcut, SIGNAL(activated()), SLOT(placeUnderCursor()));
}

//------------------------------------------------------------------------------
pqPeelSurfacePlacementWidget::~pqPeelSurfacePlacementWidget()
{
  delete this->Shortcut;
}

//------------------------------------------------------------------------------
void pqPeelSurfacePlacementWidget::setView(pqView* view)
{
  this->Superclass::setView(view);
  if (this->RenderView)
  {
    this->RenderView->widget()->removeEventFilter(this);
  }
  this->RenderView = qobject_cast<pqRenderView*>(view);
  if (this->RenderView && this->Shortcut)
  {
    this->Shortcut->setContextWidget(this->RenderView->widget());
    this->RenderView->widget()->installEventFilter(this);
  }
}

//------------------------------------------------------------------------------
vtkSMProxy* pqPeelSurfacePlacementWidget::findPeelVolume() const
{
  if (!this->RenderView)
  {
    return nullptr;
  }
  for (pqRepresentation* representation : this->RenderView->getRepresentations())
  {
    vtkSMProxy* composite = representation->getProxy();
    vtkSMProperty* peelProperty = composite ? composite->GetProperty("Peel") : nullptr;
    if (!peelProperty || !representation->isVisible() ||
      !composite->GetProperty("Representation") ||
      strcmp(vtkSMPropertyHelper(composite, "Representation").GetAsString(), "Peel Volume") != 0)
    {
      continue;
    }
    // The exposed Peel property belongs to the Peel Volume representation's
    // own proxy, which the pick helper needs.
    vtkSMProxy* peelVolume = peelProperty->GetParent();
    if (Holds(peelVolume, "Peel", this->proxy()) || Holds(peelVolume, "MorePeels", this->proxy()))
    {
      return peelVolume;
    }
  }
  return nullptr;
}

//------------------------------------------------------------------------------
void pqPeelSurfacePlacementWidget::placeUnderCursor()
{
  vtkSMRenderViewProxy* viewProxy =
    this->RenderView ? this->RenderView->getRenderViewProxy() : nullptr;
  vtkRenderWindowInteractor* interactor = viewProxy ? viewProxy->GetInteractor() : nullptr;
  if (interactor)
  {
    const int* position = interactor->GetEventPosition();
    this->placeAt(position[0], position[1]);
  }
}

//------------------------------------------------------------------------------
bool pqPeelSurfacePlacementWidget::placeAt(int x, int y)
{
  vtkSMProxy* peelVolume = this->findPeelVolume();
  if (!peelVolume)
  {
    this->Status->setText(tr("No Peel Volume in this view draws this peel: nothing placed."));
    return false;
  }
  // The ray under the cursor, from the near to the far clipping plane, in
  // world coordinates; the client's camera is the view's.
  vtkRenderer* renderer = this->RenderView->getRenderViewProxy()->GetRenderer();
  double ray[2][3];
  for (int end = 0; end < 2; ++end)
  {
    renderer->SetDisplayPoint(x, y, end);
    renderer->DisplayToWorld();
    const double* world = renderer->GetWorldPoint();
    for (int i = 0; i < 3; ++i)
    {
      ray[end][i] = world[i] / world[3];
    }
  }
  vtkSmartPointer<vtkSMProxy> helper;
  helper.TakeReference(
    peelVolume->GetSessionProxyManager()->NewProxy("misc", "PeelSurfacePickHelper"));
  if (!helper)
  {
    this->Status->setText(tr("The PeelAway plugin is not loaded on the server."));
    return false;
  }
  vtkSMPropertyHelper(helper, "Representation").Set(peelVolume);
  vtkSMPropertyHelper(helper, "NearPoint").Set(ray[0], 3);
  vtkSMPropertyHelper(helper, "FarPoint").Set(ray[1], 3);
  helper->UpdateVTKObjects();
  helper->InvokeCommand("Update");
  helper->UpdatePropertyInformation();
  if (vtkSMPropertyHelper(helper, "SurfacePicked").GetAsInt() != 1)
  {
    this->Status->setText(tr("No surface under the cursor: the peel stays where it was."));
    return false;
  }
  double point[3], normal[3];
  vtkSMPropertyHelper(helper, "SurfacePoint").Get(point, 3);
  vtkSMPropertyHelper(helper, "Normal").Get(normal, 3);
  vtkSMProxy* peel = this->proxy();
  vtkSMPropertyHelper(peel, "SurfacePoint").Set(point, 3);
  vtkSMPropertyHelper(peel, "Normal").Set(normal, 3);
  peel->UpdateVTKObjects();
  this->Status->setText(tr("Placed at (%1, %2, %3).")
                          .arg(point[0], 0, 'g', 5)
                          .arg(point[1], 0, 'g', 5)
                          .arg(point[2], 0, 'g', 5));
  Q_EMIT this->changeAvailable();
  Q_EMIT this->changeFinished();
  this->RenderView->render();
  return true;
}

//------------------------------------------------------------------------------
bool pqPeelSurfacePlacementWidget::eventFilter(QObject* watched, QEvent* event)
{
  // P reaches the view as a key press where no enabled shortcut took it:
  // this widget's shortcut is enabled but the view's window is not active
  // (no window manager), or another widget's P was enabled and has been
  // disabled since (as the volume's hidden Slice plane does) and none is.
  if (this->RenderView && watched == this->RenderView->widget() &&
    event->type() == QEvent::KeyPress && this->isVisible())
  {
    auto* key = static_cast<QKeyEvent*>(event);
    const QKeySequence p(tr("P"));
    pqModalShortcut* active = pqKeySequences::instance().active(p);
    if (key->key() == Qt::Key_P && key->modifiers() == Qt::NoModifier && !key->isAutoRepeat() &&
      (active == this->Shortcut || !active))
    {
      this->placeUnderCursor();
      return true;
    }
  }
  return this->Superclass::eventFilter(watched, event);
}
