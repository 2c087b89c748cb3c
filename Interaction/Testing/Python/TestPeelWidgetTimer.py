"""The opening animation in a live X event loop (vtkPeelWidget's timers).

VTK 9.1's X interactor frees a repeating timer that is destroyed from its
own TimerEvent while it still iterates over it; vtkPeelWidget must retire
its animation timer another way. The test runs five openings (0.2 s each)
in a real event loop, allocating as renders do between ticks, and checks
that the loop survives, that each opening ends exactly at its angle, and
that the widget stops animating. (Destroying the timer from its own
callback crashed or hung this test in 4 of 4 runs when tried.)
"""

import os
import sys
import time

import peelaway
from vtkmodules.vtkCommonCore import vtkCommand, vtkDoubleArray
from vtkmodules.vtkRenderingCore import vtkRenderWindowInteractor

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                                "Testing", "Python"))
from peel_test_scene import peel_pipeline  # noqa: E402 (after the path)


def main():
    phantom = peelaway.vtkPeelPhantomSource()
    phantom.SetDimensions(32, 32, 32)
    mapper, volume, renderer, window = peel_pipeline(phantom, 96, offscreen=False)
    interactor = vtkRenderWindowInteractor()
    interactor.SetRenderWindow(window)
    interactor.Initialize()

    widget = peelaway.vtkPeelWidget()
    widget.SetInteractor(interactor)
    rep = widget.GetPeelRepresentation()
    rep.SetVolume(volume)
    mapper.SetPeel(rep.GetPeel())
    rep.SetAnimationDuration(0.2)
    widget.EnabledOn()
    renderer.ResetCamera()
    window.Render()
    if not rep.PlaceAtDisplayPosition(48, 48):
        raise SystemExit("the click at the centre missed the phantom")

    targets = [100.0, 60.0, 150.0, 30.0, 120.0]
    state = {"opening": -1, "ends": [], "start": time.time(), "keep": []}

    def on_timer(caller, _event):
        # Ticks can still arrive after TerminateApp, before the loop returns.
        if state.get("done"):
            return
        # Allocate as a render does, so that a freed timer node is reused.
        state["keep"] = [vtkDoubleArray() for _ in range(200)]
        if state["opening"] >= 0 and rep.GetAnimating():
            return
        if state["opening"] >= 0:
            state["ends"].append((rep.GetPeel().GetAngle(), rep.GetAnimating()))
        state["opening"] += 1
        if state["opening"] < len(targets):
            rep.GetPeel().SetAngle(targets[state["opening"]])
            widget.Animate()
        else:
            state["done"] = True
            caller.TerminateApp()
        if time.time() - state["start"] > 20.0:
            state["done"] = True
            caller.TerminateApp()

    interactor.AddObserver(vtkCommand.TimerEvent, on_timer)
    interactor.CreateRepeatingTimer(20)
    interactor.Start()

    print("openings", len(state["ends"]), "final angles", [a for a, _ in state["ends"]])
    failures = 0
    if len(state["ends"]) != len(targets):
        print("FAILED: the loop ended after", len(state["ends"]), "openings")
        failures += 1
    for (angle, animating), target in zip(state["ends"], targets):
        if angle != target or animating:
            print("FAILED: an opening ended at", angle, "animating", animating, "for", target)
            failures += 1
    widget.EnabledOff()
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
