/**
 * @file vtkPeelCameraMath.h
 * @brief VTK-free math that turns a camera into the vectors a peel is
 * oriented by (docs/DESIGN.md §3.4), in the volume's data space.
 *
 * A view-dependent peel needs the unit view vector at its surface point
 * (from the point toward the eye); a screen-aligned one also needs the
 * camera's right vector. Both are given in world space by the camera and
 * taken to data space by the inverse of the prop's matrix. The caller
 * inverts the prop's matrix (vtkMatrix4x4::Invert) and passes it in, so
 * that this header does no inversion of its own. Unit tested in
 * TestPeelCameraMath.
 */

#ifndef vtkPeelCameraMath_h
#define vtkPeelCameraMath_h

#include <glm/glm.hpp>

#include <cmath>

namespace vtkPeelMath
{
/// m * v, each row summed left to right (as vtkMatrix4x4::MultiplyPoint
/// does, so that both give the same bits).
inline glm::dvec4 MultiplyInOrder(const glm::dmat4& m, const glm::dvec4& v)
{
  glm::dvec4 out;
  for (int r = 0; r < 4; ++r)
  {
    out[r] = m[0][r] * v[0] + m[1][r] * v[1] + m[2][r] * v[2] + m[3][r] * v[3];
  }
  return out;
}

/// What a camera says about the view, in world space.
struct CameraView
{
  glm::dvec3 Position = glm::dvec3(0.0);
  glm::dvec3 DirectionOfProjection = glm::dvec3(0.0, 0.0, -1.0);
  glm::dvec3 ViewUp = glm::dvec3(0.0, 1.0, 0.0);
  bool Parallel = false;
};

/**
 * The unit vector from surfacePoint (data space) toward the eye, in data
 * space; minus the direction of projection for a parallel camera, or where
 * the eye sits on the surface point.
 */
inline glm::dvec3 ViewVectorInData(
  const CameraView& camera, const glm::dmat4& worldToData, const glm::dvec3& surfacePoint)
{
  const glm::dvec4 dirData =
    MultiplyInOrder(worldToData, glm::dvec4(-camera.DirectionOfProjection, 0.0));
  const glm::dvec4 eyeData = MultiplyInOrder(worldToData, glm::dvec4(camera.Position, 1.0));
  const glm::dvec3 toEye(eyeData.x / eyeData.w - surfacePoint.x,
    eyeData.y / eyeData.w - surfacePoint.y, eyeData.z / eyeData.w - surfacePoint.z);
  const double length = std::sqrt(toEye.x * toEye.x + toEye.y * toEye.y + toEye.z * toEye.z);
  const double dirLength =
    std::sqrt(dirData.x * dirData.x + dirData.y * dirData.y + dirData.z * dirData.z);
  const bool useDirection = camera.Parallel || !(length > 0.0);
  return useDirection ? glm::dvec3(dirData) / dirLength : toEye / length;
}

/// The camera's right (direction of projection x view up) in data space.
inline glm::dvec3 RightVectorInData(const CameraView& camera, const glm::dmat4& worldToData)
{
  const glm::dvec3& dop = camera.DirectionOfProjection;
  const glm::dvec3& up = camera.ViewUp;
  const glm::dvec4 right(
    dop.y * up.z - dop.z * up.y, dop.z * up.x - dop.x * up.z, dop.x * up.y - dop.y * up.x, 0.0);
  return glm::dvec3(MultiplyInOrder(worldToData, right));
}
}

#endif
// VTK-HeaderTest-Exclude: vtkPeelCameraMath.h
