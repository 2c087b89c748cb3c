vtk_add_test_python(
  NO_DATA NO_VALID NO_OUTPUT
  TestPeelMemory.py
  TestPeelVolumeMapper.py)
