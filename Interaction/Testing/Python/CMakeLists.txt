vtk_add_test_python(
  NO_DATA NO_VALID NO_OUTPUT
  TestPeelAnimation.py
  TestPeelOrientation.py
  TestPeelRepresentationErrors.py
  TestPeelWidgetTimer.py)
# A live event loop: if the widget's timers break it, it may hang.
set_tests_properties(PeelAway::InteractionPython-TestPeelWidgetTimer PROPERTIES TIMEOUT 120)
