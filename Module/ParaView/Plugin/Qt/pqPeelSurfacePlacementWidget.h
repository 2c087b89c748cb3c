/**
 * @class   pqPeelSurfacePlacementWidget
 * @brief   A peel's surface point and normal on its panel, placed by a key
 * press on the rendered surface
 *
 * pqPeelSurfacePlacementWidget is the panel widget of a Peel's "Surface
 * Placement" group (panel_widget="PeelSurfacePlacement", functions
 * SurfacePoint and Normal). It shows both as numbers, and pressing P over the
 * render view places the peel on the first visible surface under the cursor
 * (ParaView's key for placing a 3D widget on a surface): the pick runs on the
 * server, where the data is, through the Peel Volume representation that
 * draws this peel in the view (the PeelSurfacePickHelper proxy), and the
 * picked point and outward normal are set on the peel. A view in which no
 * Peel Volume shows the peel, or a miss, is said on the panel and leaves the
 * peel as it was.
 *
 * @sa
 * vtkPeelSurfacePickHelper vtkPeelVolumeRepresentation pqPointPickingHelper
 */

#ifndef pqPeelSurfacePlacementWidget_h
#define pqPeelSurfacePlacementWidget_h

#include "pqPropertyWidget.h"

#include <QPointer>

class QLabel;
class pqModalShortcut;
class pqRenderView;
class vtkSMPropertyGroup;

class pqPeelSurfacePlacementWidget : public pqPropertyWidget
{
  Q_OBJECT
  typedef pqPropertyWidget Superclass;

public:
  pqPeelSurfacePlacementWidget(
    vtkSMProxy* peel, vtkSMPropertyGroup* group, QWidget* parent = nullptr);
  ~pqPeelSurfacePlacementWidget() override;

  /// Follows the panel's view: the key press is taken over its render view.
  void setView(pqView* view) override;

  /**
   * Places the peel on the first visible surface under display position
   * (x, y) of the view (pixels, origin at the bottom left). Returns whether
   * it hit; the peel is unchanged otherwise.
   */
  bool placeAt(int x, int y);

  /// Takes P pressed over the render view where no shortcut took it.
  bool eventFilter(QObject* watched, QEvent* event) override;

private Q_SLOTS:
  /// Places the peel under the view's last mouse position.
  void placeUnderCursor();

private:
  Q_DISABLE_COPY(pqPeelSurfacePlacementWidget);

  /// The Peel Volume representation (its own proxy, not the composite) in
  /// the view that draws this peel, first or among More Peels; null if none.
  vtkSMProxy* findPeelVolume() const;

  QPointer<pqRenderView> RenderView;
  QPointer<pqModalShortcut> Shortcut;
  QLabel* Status = nullptr;
};

#endif
