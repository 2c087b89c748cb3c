// vtkPeelDeformFilter streams: an output piece asks only for the
// input it reads (its own points and, in the template box, their sources
// through the peel, plus a voxel), and the pieces, computed one by one from
// input pieces that the phantom makes to that request, equal the whole
// output voxel for voxel: on a phantom with a fixed peel,
// in eight slabs along each axis, with and without feature alignment and
// subdivision. A slab away from the peel asks for little more than itself;
// with the default empty value (the whole input's minimum) the filter asks
// for the whole input.
#include "PeelTestCheck.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPeel.h"
#include "vtkPeelDeformFilter.h"
#include "vtkPeelPhantomSource.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <string>

namespace
{
using peeltest::Check;

/// Points of the piece that differ from the whole output (or -1 if the
/// piece does not lie in it).
vtkIdType Differences(vtkImageData* whole, vtkImageData* piece)
{
  int we[6], pe[6];
  whole->GetExtent(we);
  piece->GetExtent(pe);
  auto* w = vtkFloatArray::SafeDownCast(whole->GetPointData()->GetScalars());
  auto* p = vtkFloatArray::SafeDownCast(piece->GetPointData()->GetScalars());
  if (!w || !p)
  {
    return -1;
  }
  vtkIdType differing = 0;
  for (int k = pe[4]; k <= pe[5]; ++k)
  {
    for (int j = pe[2]; j <= pe[3]; ++j)
    {
      for (int i = pe[0]; i <= pe[1]; ++i)
      {
        int ijk[3] = { i, j, k };
        const vtkIdType a = whole->ComputePointId(ijk);
        const vtkIdType b = piece->ComputePointId(ijk);
        differing += !(w->GetValue(a) == p->GetValue(b));
      }
    }
  }
  return differing;
}
}

int TestPeelDeformFilterStreaming(int, char*[])
{
  vtkNew<vtkPeelPhantomSource> phantom;
  phantom->SetDimensions(40, 36, 32);
  phantom->Update();
  vtkNew<vtkPeel> peel;
  peel->SetSurfacePoint(19.5, 17.5, 29.0);
  peel->SetNormal(0.2, 0.0, 1.0);
  peel->SetHalfExtents(10.0, 8.0, 10.0);
  peel->SetDepth(7.0);
  peel->SetAngle(120.0);
  const double view[3] = { 0.3, -0.6, 0.74 };
  peel->UpdateTemplateMatrix(view);
  vtkNew<vtkMatrix4x4> fixed;
  fixed->DeepCopy(peel->GetTemplateMatrix());
  peel->SetTemplateMatrix(fixed);
  peel->SetOrientationModeToFixed();

  int failures = 0;
  for (int variant = 0; variant < 3; ++variant)
  {
    vtkNew<vtkPeelDeformFilter> deform;
    deform->SetInputConnection(phantom->GetOutputPort(0));
    deform->SetPeel(peel);
    deform->SetEmptyValue(0.0); // a set value: the filter streams
    if (variant == 1)
    {
      deform->SetFeatureMask(phantom->GetLabelOutput());
      deform->SetFeatureLabel(vtkPeelPhantomSource::Bone);
      deform->SetAlignmentToFeature();
    }
    if (variant == 2)
    {
      deform->SetSubdivision(2);
    }
    deform->Update();
    vtkNew<vtkImageData> whole;
    whole->DeepCopy(deform->GetOutput());
    if (variant == 1)
    {
      // The mask through the pipeline (input port 1) gives the same output.
      vtkNew<vtkPeelDeformFilter> piped;
      piped->SetInputConnection(phantom->GetOutputPort(0));
      piped->SetFeatureMaskConnection(phantom->GetOutputPort(1));
      piped->SetPeel(peel);
      piped->SetEmptyValue(0.0);
      piped->SetFeatureLabel(vtkPeelPhantomSource::Bone);
      piped->SetAlignmentToFeature();
      piped->Update();
      Check(Differences(whole, piped->GetOutput()) == 0,
        "the feature mask on input port 1: the same output as SetFeatureMask");
    }
    int we[6];
    whole->GetExtent(we);
    const char* name =
      variant == 0 ? "axis-aligned" : (variant == 1 ? "feature-aligned" : "subdivided");
    vtkInformation* inputRequest = phantom->GetOutputInformation(0);
    for (int axis = 0; axis < 3; ++axis)
    {
      const int slabs = 8;
      long long requested = 0, smallest = -1;
      for (int s = 0; s < slabs; ++s)
      {
        int piece[6];
        std::copy(we, we + 6, piece);
        const int n = we[2 * axis + 1] - we[2 * axis] + 1;
        piece[2 * axis] = we[2 * axis] + s * n / slabs;
        piece[2 * axis + 1] = we[2 * axis] + (s + 1) * n / slabs - 1;
        // Both run again: the phantom makes only what the filter asks for.
        phantom->Modified();
        deform->Modified();
        deform->UpdateExtent(piece);
        int got[6];
        deform->GetOutput()->GetExtent(got);
        Check(std::equal(got, got + 6, piece), std::string(name) + ": the piece asked for");
        const vtkIdType off = Differences(whole, deform->GetOutput());
        int in[6];
        vtkStreamingDemandDrivenPipeline::GetUpdateExtent(inputRequest, in);
        const long long points =
          static_cast<long long>(in[1] - in[0] + 1) * (in[3] - in[2] + 1) * (in[5] - in[4] + 1);
        requested += points;
        smallest = smallest < 0 ? points : std::min(smallest, points);
        if (off != 0)
        {
          std::cerr << "FAILED: " << name << ", axis " << axis << ", slab " << s << ": " << off
                    << " points differ from the whole output\n";
          ++failures;
        }
      }
      const long long all = 40LL * 36 * 32;
      std::cout << name << ", 8 slabs along axis " << axis << ": the input points asked for "
                << requested << " in all (" << 100.0 * requested / (8.0 * all)
                << "% of 8 whole inputs), the smallest slab " << 100.0 * smallest / all << "%\n";
      Check(smallest < all / 3, std::string(name) + ": a slab away from the peel asks for less");
    }
  }

  // The default empty value needs the whole input.
  vtkNew<vtkPeelDeformFilter> unset;
  unset->SetInputConnection(phantom->GetOutputPort(0));
  unset->SetPeel(peel);
  int corner[6] = { 0, 4, 0, 4, 0, 4 };
  phantom->Modified();
  unset->UpdateExtent(corner);
  int in[6];
  vtkStreamingDemandDrivenPipeline::GetUpdateExtent(phantom->GetOutputInformation(0), in);
  Check(in[0] == 0 && in[1] == 39 && in[2] == 0 && in[3] == 35 && in[4] == 0 && in[5] == 31,
    "the default empty value: the whole input");
  Check(failures == 0, "every piece equals the whole output");
  return peeltest::Result();
}
