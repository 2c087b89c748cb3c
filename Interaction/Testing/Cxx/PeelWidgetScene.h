// Test helper: the scene the widget tests replay their events in, a smooth
// 96^3 phantom (SmoothWidth 3, for the reason TestPeelWidget gives) seen
// from (30, 25) degrees at 300x300, with an interactor, a trackball style
// and a vtkPeelWidget whose representation places the scene's peel; and a
// counter of widget events.
#ifndef PeelWidgetScene_h
#define PeelWidgetScene_h

#include "PeelTestScene.h"

#include "vtkCallbackCommand.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNew.h"
#include "vtkPeelRepresentation.h"
#include "vtkPeelWidget.h"
#include "vtkRenderWindowInteractor.h"

#include <algorithm>

namespace peeltest
{
inline vtkSmartPointer<vtkPeelPhantomSource> MakeWidgetPhantom()
{
  auto phantom = vtkSmartPointer<vtkPeelPhantomSource>::New();
  phantom->SetDimensions(96, 96, 96);
  phantom->SetSmoothWidth(3.0);
  phantom->Update();
  return phantom;
}

/// Counts the events its Command observes.
struct EventCounter
{
  int Count = 0;
  vtkNew<vtkCallbackCommand> Command;
  EventCounter()
  {
    this->Command->SetClientData(&this->Count);
    this->Command->SetCallback(
      [](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
  }
};

struct WidgetScene
{
  vtkSmartPointer<vtkPeelPhantomSource> Phantom = MakeWidgetPhantom();
  Scene View{ this->Phantom, 300, 300 };
  vtkNew<vtkRenderWindowInteractor> Interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> Style;
  vtkNew<vtkPeelWidget> Widget;
  vtkNew<vtkPeelRepresentation> Representation;
  double Center[3];
  double Axes[3];
  double Radius; // the smallest semi-axis of the outer ellipsoid

  WidgetScene()
  {
    this->Phantom->GetOuterEllipsoid(this->Center, this->Axes);
    this->Radius = std::min(this->Axes[0], std::min(this->Axes[1], this->Axes[2]));
    this->Interactor->SetInteractorStyle(this->Style);
    this->Interactor->SetRenderWindow(this->View.Window);
    this->Widget->SetInteractor(this->Interactor);
    this->Representation->SetPeel(this->View.Peel);
    this->Representation->SetVolume(this->View.Volume);
  }

  /// Points the camera (ResetCamera sees the bounds of the peels as they
  /// are set now), gives the widget its representation, enables it and
  /// renders.
  void Enable()
  {
    LookAt(this->View.Renderer, this->Phantom, 30.0, 25.0);
    this->Widget->SetRepresentation(this->Representation);
    this->Widget->EnabledOn();
    this->View.Window->Render();
  }
};
}

#endif
