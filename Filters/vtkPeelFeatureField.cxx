#include "vtkPeelFeatureField.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArray.h"
#include "vtkDataArrayRange.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkPeelFeatureField);
vtkCxxSetObjectMacro(vtkPeelFeatureField, Mask, vtkImageData);

namespace
{
constexpr int Clamp = vtkPeelFeatureField::MaximumDistance;

// 1 where the label is the feature's, 0 elsewhere.
struct MarkFeature
{
  template <typename Array>
  void operator()(Array* labels, std::uint8_t* inside, int label, vtkIdType& count) const
  {
    const auto values = vtk::DataArrayValueRange<1>(labels);
    const vtkIdType n = values.size();
    vtkSMPTools::For(0, n,
      [&](vtkIdType begin, vtkIdType end)
      {
        for (vtkIdType i = begin; i < end; ++i)
        {
          inside[i] = static_cast<double>(values[i]) == label ? 1 : 0;
        }
      });
    count = 0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      count += inside[i];
    }
  }
};

/**
 * Chebyshev distance (voxels, clamped to Clamp) from every voxel to the
 * nearest voxel whose class is target. Separable: the max-norm distance is
 * min over dz of max(|dz|, min over dy of max(|dy|, distance along x)), so
 * one pass per axis; the y and z passes work on whole rows.
 */
void Distance(const std::uint8_t* inside, std::uint8_t target, const int dims[3],
  std::vector<std::uint8_t>& out)
{
  const vtkIdType nx = dims[0], ny = dims[1], nz = dims[2];
  const vtkIdType slice = nx * ny;
  std::vector<std::uint8_t> along(static_cast<std::size_t>(slice * nz));
  out.assign(along.size(), 0);
  // x: two sweeps per row.
  vtkSMPTools::For(0, ny * nz,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType row = begin; row < end; ++row)
      {
        const std::uint8_t* in = inside + row * nx;
        std::uint8_t* a = along.data() + row * nx;
        int d = Clamp;
        for (vtkIdType x = 0; x < nx; ++x)
        {
          d = in[x] == target ? 0 : std::min(d + 1, Clamp);
          a[x] = static_cast<std::uint8_t>(d);
        }
        d = Clamp;
        for (vtkIdType x = nx - 1; x >= 0; --x)
        {
          d = in[x] == target ? 0 : std::min(d + 1, Clamp);
          a[x] = static_cast<std::uint8_t>(std::min<int>(a[x], d));
        }
      }
    });
  // y, then z: min over the window of max(offset, distance so far).
  // (The axis is said, not inferred from the stride: with one row per
  // slice, the y and z strides are equal.)
  auto pass = [&](const std::vector<std::uint8_t>& from, std::vector<std::uint8_t>& to, bool alongY)
  {
    vtkSMPTools::For(0, nz,
      [&](vtkIdType zBegin, vtkIdType zEnd)
      {
        for (vtkIdType z = zBegin; z < zEnd; ++z)
        {
          for (vtkIdType y = 0; y < ny; ++y)
          {
            const vtkIdType row = z * slice + y * nx;
            const vtkIdType index = alongY ? y : z;
            const vtkIdType stride = alongY ? nx : slice;
            const vtkIdType count = alongY ? ny : nz;
            std::uint8_t* result = to.data() + row;
            std::copy(from.begin() + row, from.begin() + row + nx, result);
            for (int offset = 1; offset < Clamp; ++offset)
            {
              const auto o = static_cast<std::uint8_t>(offset);
              for (const int sign : { -1, 1 })
              {
                const vtkIdType other = index + sign * offset;
                if (other < 0 || other >= count)
                {
                  continue;
                }
                const std::uint8_t* source = from.data() + row + sign * offset * stride;
                for (vtkIdType x = 0; x < nx; ++x)
                {
                  result[x] = std::min(result[x], std::max(o, source[x]));
                }
              }
            }
          }
        }
      });
  };
  pass(along, out, true);
  pass(out, along, false);
  out.swap(along);
}

bool Near(double a, double b, double tolerance)
{
  return std::abs(a - b) <= tolerance;
}
}

//------------------------------------------------------------------------------
vtkPeelFeatureField::vtkPeelFeatureField()
  : Mask(nullptr)
  , Label(1)
{
}

//------------------------------------------------------------------------------
vtkPeelFeatureField::~vtkPeelFeatureField()
{
  this->SetMask(nullptr);
}

//------------------------------------------------------------------------------
vtkMTimeType vtkPeelFeatureField::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  return this->Mask ? std::max(t, this->Mask->GetMTime()) : t;
}

//------------------------------------------------------------------------------
std::string vtkPeelFeatureField::Check(vtkImageData* volume)
{
  vtkImageData* mask = this->Mask;
  if (!mask)
  {
    return "no feature mask is set";
  }
  vtkDataArray* labels = mask->GetPointData()->GetScalars();
  if (!labels)
  {
    return "the feature mask has no point scalars";
  }
  if (labels->GetNumberOfComponents() != 1)
  {
    return "the feature mask has " + std::to_string(labels->GetNumberOfComponents()) +
      " components; it needs one label per voxel";
  }
  const int type = labels->GetDataType();
  if (type == VTK_FLOAT || type == VTK_DOUBLE || !labels->IsNumeric())
  {
    return std::string("the feature mask's scalars are ") + labels->GetDataTypeAsString() +
      "; labels must be integers (char, short, int or long types)";
  }
  if (labels->GetNumberOfTuples() != mask->GetNumberOfPoints() || mask->GetNumberOfPoints() == 0)
  {
    return "the feature mask has " + std::to_string(labels->GetNumberOfTuples()) + " labels for " +
      std::to_string(mask->GetNumberOfPoints()) + " points";
  }
  if (volume)
  {
    int md[3], vd[3];
    mask->GetDimensions(md);
    volume->GetDimensions(vd);
    const double* ms = mask->GetSpacing();
    const double* vs = volume->GetSpacing();
    const double* mo = mask->GetOrigin();
    const double* vo = volume->GetOrigin();
    // The same points: the same extent (not only as many points) too.
    bool same = std::equal(mask->GetExtent(), mask->GetExtent() + 6, volume->GetExtent());
    for (int axis = 0; axis < 3; ++axis)
    {
      const double tolerance = 1e-6 * std::abs(vs[axis]);
      same = same && Near(ms[axis], vs[axis], tolerance) && Near(mo[axis], vo[axis], tolerance);
    }
    for (int i = 0; i < 9; ++i)
    {
      same = same &&
        Near(mask->GetDirectionMatrix()->GetData()[i], volume->GetDirectionMatrix()->GetData()[i],
          1e-9);
    }
    if (!same)
    {
      std::ostringstream problem;
      problem << "the feature mask is on another grid than the volume: " << md[0] << "x" << md[1]
              << "x" << md[2] << " points, origin (" << mo[0] << ", " << mo[1] << ", " << mo[2]
              << "), spacing (" << ms[0] << ", " << ms[1] << ", " << ms[2] << ") against " << vd[0]
              << "x" << vd[1] << "x" << vd[2] << ", (" << vo[0] << ", " << vo[1] << ", " << vo[2]
              << "), (" << vs[0] << ", " << vs[1] << ", " << vs[2]
              << ") (directions must match too); resample it onto the volume's grid, e.g. with "
                 "vtkImageReslice and nearest interpolation";
      return problem.str();
    }
  }
  if (!this->UpdateField())
  {
    return "the feature mask could not be read";
  }
  if (this->FeatureVoxels == 0)
  {
    return "the feature mask has no voxel of label " + std::to_string(this->Label);
  }
  return std::string();
}

//------------------------------------------------------------------------------
bool vtkPeelFeatureField::UpdateField()
{
  if (this->Field && this->FieldTime >= this->GetMTime())
  {
    return true;
  }
  this->Field = nullptr;
  this->FeatureVoxels = 0;
  vtkDataArray* labels = this->Mask ? this->Mask->GetPointData()->GetScalars() : nullptr;
  if (!labels || labels->GetNumberOfComponents() != 1 ||
    labels->GetNumberOfTuples() != this->Mask->GetNumberOfPoints())
  {
    return false;
  }
  const vtkIdType n = labels->GetNumberOfTuples();
  std::vector<std::uint8_t> inside(static_cast<std::size_t>(n));
  MarkFeature mark;
  using Dispatcher = vtkArrayDispatch::DispatchByValueType<vtkArrayDispatch::Integrals>;
  if (!Dispatcher::Execute(labels, mark, inside.data(), this->Label, this->FeatureVoxels))
  {
    return false; // not an integer array
  }

  int dims[3];
  this->Mask->GetDimensions(dims);
  // The feature's index extent: beyond it, grown by the clamp distance,
  // every voxel is outside at the clamp, so only that box is computed.
  const vtkIdType nx = dims[0], ny = dims[1];
  std::vector<int> slices(6 * static_cast<std::size_t>(dims[2]));
  vtkSMPTools::For(0, dims[2],
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType k = begin; k < end; ++k)
      {
        int* e = slices.data() + 6 * k;
        e[0] = e[2] = VTK_INT_MAX;
        e[1] = e[3] = -1;
        for (vtkIdType j = 0; j < ny; ++j)
        {
          const std::uint8_t* row = inside.data() + nx * (j + ny * k);
          for (vtkIdType i = 0; i < nx; ++i)
          {
            if (row[i])
            {
              e[0] = std::min(e[0], static_cast<int>(i));
              e[1] = std::max(e[1], static_cast<int>(i));
              e[2] = std::min(e[2], static_cast<int>(j));
              e[3] = std::max(e[3], static_cast<int>(j));
            }
          }
        }
      }
    });
  int extent[6] = { VTK_INT_MAX, -1, VTK_INT_MAX, -1, VTK_INT_MAX, -1 };
  for (int k = 0; k < dims[2]; ++k)
  {
    const int* e = slices.data() + 6 * k;
    if (e[1] >= 0)
    {
      extent[0] = std::min(extent[0], e[0]);
      extent[1] = std::max(extent[1], e[1]);
      extent[2] = std::min(extent[2], e[2]);
      extent[3] = std::max(extent[3], e[3]);
      extent[4] = std::min(extent[4], k);
      extent[5] = k;
    }
  }
  std::copy(extent, extent + 6, this->FeatureExtent);

  auto field = vtkSmartPointer<vtkImageData>::New();
  field->CopyStructure(this->Mask);
  vtkNew<vtkUnsignedCharArray> encoded;
  encoded->SetName("FeatureDistance");
  encoded->SetNumberOfTuples(n);
  std::uint8_t* out = encoded->GetPointer(0);
  // s = 0.5 - d inside, d - 0.5 outside; stored as (s + 8) * 16.
  const auto far = static_cast<std::uint8_t>(128 + 16 * Clamp - 8);
  std::fill(out, out + n, far);
  if (this->FeatureVoxels > 0)
  {
    int lo[3], sub[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      lo[axis] = std::max(0, extent[2 * axis] - Clamp);
      sub[axis] = std::min(dims[axis] - 1, extent[2 * axis + 1] + Clamp) - lo[axis] + 1;
    }
    const vtkIdType count = static_cast<vtkIdType>(sub[0]) * sub[1] * sub[2];
    std::vector<std::uint8_t> box(static_cast<std::size_t>(count));
    auto forRows = [&](auto&& body)
    {
      vtkSMPTools::For(0, static_cast<vtkIdType>(sub[1]) * sub[2],
        [&](vtkIdType begin, vtkIdType end)
        {
          for (vtkIdType row = begin; row < end; ++row)
          {
            const vtkIdType j = row % sub[1], k = row / sub[1];
            body(row * sub[0], lo[0] + nx * (lo[1] + j + ny * (lo[2] + k)));
          }
        });
    };
    forRows([&](vtkIdType to, vtkIdType from)
      { std::copy(inside.begin() + from, inside.begin() + from + sub[0], box.begin() + to); });
    std::vector<std::uint8_t> toFeature, toOutside;
    Distance(box.data(), 1, sub, toFeature);
    Distance(box.data(), 0, sub, toOutside);
    forRows(
      [&](vtkIdType at, vtkIdType to)
      {
        for (int i = 0; i < sub[0]; ++i)
        {
          const bool in = box[at + i] != 0;
          const int d = in ? toOutside[at + i] : toFeature[at + i];
          out[to + i] = static_cast<std::uint8_t>(in ? 136 - 16 * d : 120 + 16 * d);
        }
      });
  }
  field->GetPointData()->SetScalars(encoded);
  this->Field = field;
  this->FieldTime = this->GetMTime();
  return true;
}

//------------------------------------------------------------------------------
vtkImageData* vtkPeelFeatureField::GetField()
{
  return this->Check(nullptr).empty() ? this->Field.Get() : nullptr;
}

//------------------------------------------------------------------------------
vtkIdType vtkPeelFeatureField::GetNumberOfFeatureVoxels()
{
  return this->Check(nullptr).empty() ? this->FeatureVoxels : 0;
}

//------------------------------------------------------------------------------
void vtkPeelFeatureField::GetFeatureExtent(int extent[6])
{
  const bool usable = this->Check(nullptr).empty();
  for (int i = 0; i < 6; ++i)
  {
    extent[i] = usable ? this->FeatureExtent[i] : (i % 2 ? -1 : 0);
  }
}

//------------------------------------------------------------------------------
void vtkPeelFeatureField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mask: " << this->Mask << "\n";
  os << indent << "Label: " << this->Label << "\n";
  os << indent << "MaximumDistance: " << MaximumDistance << "\n";
}
