// Builds a peel template and the phantom through an installed PeelAway and
// prints what they contain: the smallest C++ program using the library.
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPeelPhantomSource.h"
#include "vtkPeelTemplateSource.h"
#include "vtkPointData.h"

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  const double angle = argc > 1 ? std::atof(argv[1]) : 90.0;
  vtkNew<vtkPeelTemplateSource> peel;
  peel->SetResolution(32, 32, 32);
  peel->SetAngle(angle);
  peel->Update();

  vtkIdType counts[4] = { 0, 0, 0, 0 };
  vtkDataArray* values = peel->GetOutput()->GetPointData()->GetScalars();
  for (vtkIdType id = 0; id < values->GetNumberOfTuples(); ++id)
  {
    const int region = static_cast<int>(values->GetComponent(id, 3));
    if (region >= 0 && region < 4)
    {
      ++counts[region];
    }
  }
  std::cout << "template 32^3 at " << peel->GetAngle() << " degrees: untouched " << counts[0]
            << ", flap " << counts[1] << ", vacated " << counts[2] << ", flap over " << counts[3]
            << "\n";

  vtkNew<vtkPeelPhantomSource> phantom;
  phantom->SetDimensions(64, 64, 64);
  phantom->Update();
  double range[2];
  phantom->GetDensityOutput()->GetScalarRange(range);
  std::cout << "phantom 64^3: density range " << range[0] << " to " << range[1] << "\n";
  return counts[2] > 0 || angle == 0.0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
