// Event streams for PeelAway's widget tests, replayed through
// vtkInteractorEventRecorder (stream version 1.1: name, x, y, modifiers,
// key code, repeat count, key symbol).
#ifndef PeelEventReplay_h
#define PeelEventReplay_h

#include "vtkInteractorEventRecorder.h"
#include "vtkNew.h"
#include "vtkRenderWindowInteractor.h"

#include <cmath>
#include <sstream>
#include <string>

namespace peeltest
{
/// One event line; modifiers: 1 Shift, 2 Control.
inline std::string Event(const char* name, int x, int y, int modifiers = 0)
{
  std::ostringstream line;
  line << name << " " << x << " " << y << " " << modifiers << " 0 0 0\n";
  return line.str();
}

/// A press and a release at one place (a click).
inline std::string ClickStream(int x, int y, int modifiers = 0)
{
  return "# StreamVersion 1.1\n" + Event("LeftButtonPressEvent", x, y, modifiers) +
    Event("LeftButtonReleaseEvent", x, y, modifiers);
}

/// A key press (and its char event) with key symbol sym and code code.
inline std::string KeyStream(const char* sym, int code, int x = 0, int y = 0)
{
  std::ostringstream line;
  line << "# StreamVersion 1.1\nKeyPressEvent " << x << " " << y << " 0 " << code << " 0 " << sym
       << "\nCharEvent " << x << " " << y << " 0 " << code << " 0 " << sym << "\n";
  return line.str();
}

/// A stored event stream: a press, moves along direction in steps, a release.
inline std::string Drag(const double from[2], const double direction[2], double length, int steps)
{
  std::string log = "# StreamVersion 1.1\n";
  const int x0 = static_cast<int>(std::lround(from[0]));
  const int y0 = static_cast<int>(std::lround(from[1]));
  log += Event("MouseMoveEvent", x0, y0);
  log += Event("LeftButtonPressEvent", x0, y0);
  int x = x0, y = y0;
  for (int s = 1; s <= steps; ++s)
  {
    x = static_cast<int>(std::lround(from[0] + direction[0] * length * s / steps));
    y = static_cast<int>(std::lround(from[1] + direction[1] * length * s / steps));
    log += Event("MouseMoveEvent", x, y);
  }
  log += Event("LeftButtonReleaseEvent", x, y);
  return log;
}

/// Replays a stream on the interactor.
inline void Replay(vtkRenderWindowInteractor* interactor, const std::string& log)
{
  vtkNew<vtkInteractorEventRecorder> recorder;
  recorder->SetInteractor(interactor);
  recorder->ReadFromInputStringOn();
  recorder->SetInputString(log.c_str());
  recorder->Play();
  recorder->SetInteractor(nullptr);
}
}

#endif
