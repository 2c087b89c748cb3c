// Unit tests of the camera-to-peel vectors (vtkPeelCameraMath.h):
//  - perspective: the unit vector from the surface point to the eye, in
//    data space, through a rotated, scaled, translated prop;
//  - parallel projection, and an eye on the surface point: minus the
//    direction of projection;
//  - the right vector is direction of projection x view up, in data space;
//  - MultiplyInOrder gives vtkMatrix4x4::MultiplyPoint's bits.
#include "PeelTestCheck.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPeelCameraMath.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <iostream>

namespace
{
using peeltest::Check;
using namespace vtkPeelMath;

double Distance(const glm::dvec3& a, const glm::dvec3& b)
{
  return glm::length(a - b);
}
}

int TestPeelCameraMath(int, char*[])
{
  CameraView camera;
  camera.Position = glm::dvec3(0.0, 0.0, 10.0);
  camera.DirectionOfProjection = glm::dvec3(0.0, 0.0, -1.0);
  camera.ViewUp = glm::dvec3(0.0, 1.0, 0.0);
  const glm::dmat4 identity(1.0);
  Check(Distance(ViewVectorInData(camera, identity, glm::dvec3(0.0)), glm::dvec3(0, 0, 1)) < 1e-15,
    "eye straight above: +z");
  const glm::dvec3 off = ViewVectorInData(camera, identity, glm::dvec3(10.0, 0.0, 0.0));
  Check(Distance(off, glm::normalize(glm::dvec3(-10.0, 0.0, 10.0))) < 1e-15,
    "perspective: toward the eye, not along the projection");
  Check(Distance(RightVectorInData(camera, identity), glm::dvec3(1, 0, 0)) < 1e-15,
    "right = direction of projection x view up");

  // Through a prop matrix: data -> world rotates, scales and moves; the view
  // vector in data space is the data-space direction to the eye, unit length.
  glm::dmat4 dataToWorld = glm::translate(glm::dmat4(1.0), glm::dvec3(3.0, -2.0, 1.0));
  dataToWorld = glm::rotate(dataToWorld, 1.1, glm::normalize(glm::dvec3(0.3, 1.0, -0.5)));
  dataToWorld = glm::scale(dataToWorld, glm::dvec3(2.0, 0.5, 1.5));
  const glm::dmat4 worldToData = glm::inverse(dataToWorld);
  const glm::dvec3 point(4.0, 1.0, -2.0);
  const glm::dvec3 eyeData(worldToData * glm::dvec4(camera.Position, 1.0));
  const glm::dvec3 view = ViewVectorInData(camera, worldToData, point);
  std::cout << "view through a prop: " << view.x << " " << view.y << " " << view.z << "\n";
  Check(Distance(view, glm::normalize(eyeData - point)) < 1e-12, "perspective through a prop");
  Check(std::abs(glm::length(view) - 1.0) < 1e-12, "a unit vector");

  camera.Parallel = true;
  const glm::dvec3 minusDop(worldToData * glm::dvec4(0.0, 0.0, 1.0, 0.0));
  Check(Distance(ViewVectorInData(camera, worldToData, point), glm::normalize(minusDop)) < 1e-12,
    "parallel: minus the direction of projection");
  camera.Parallel = false;
  const glm::dvec3 eyePoint(worldToData * glm::dvec4(camera.Position, 1.0));
  Check(Distance(ViewVectorInData(camera, worldToData, eyePoint), glm::normalize(minusDop)) < 1e-12,
    "an eye on the surface point: minus the direction of projection");
  const glm::dvec3 rightData(worldToData * glm::dvec4(1.0, 0.0, 0.0, 0.0));
  Check(Distance(RightVectorInData(camera, worldToData), rightData) < 1e-12,
    "the right vector in data space");

  // The same bits as vtkMatrix4x4::MultiplyPoint.
  vtkNew<vtkMatrix4x4> vtk;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      vtk->SetElement(r, c, worldToData[c][r]);
    }
  }
  const double in[4] = { 0.1, 1e7, -3.3, 1.0 };
  double out[4];
  vtk->MultiplyPoint(in, out);
  const glm::dvec4 mine = MultiplyInOrder(worldToData, glm::dvec4(in[0], in[1], in[2], in[3]));
  Check(mine.x == out[0] && mine.y == out[1] && mine.z == out[2] && mine.w == out[3],
    "MultiplyInOrder has vtkMatrix4x4::MultiplyPoint's bits");
  return peeltest::Result();
}
