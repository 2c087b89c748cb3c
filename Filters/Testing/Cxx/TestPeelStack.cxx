// Several peels at once (vtkPeelStack, vtkPeelMath::SamplePeeledStack).
//  - The stack's API: order, refusals (null, twice, beyond the maximum) with
//    an error, removal, the modification time following its peels, and the
//    chained peeled bounds.
//  - The rule: a stack {A, B} is B applied to the volume as A leaves it. On
//    a random cloud of points around two overlapping peels, the stack's
//    value and source must equal the nested one-peel evaluation (B's
//    SamplePeeled reading A's SamplePeeled as its volume) exactly, with
//    region 3 on both; the order matters (B then A differs somewhere); a
//    point inside no box reads the volume itself.
#include "PeelTestCheck.h"
#include "vtkPeel.h"
#include "vtkPeelMatrix.h"
#include "vtkPeelSamplingRules.h"
#include "vtkPeelStack.h"
#include "vtkTestErrorObserver.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"

#include "vtkPointData.h"
#include <algorithm>
#include <cmath>

#include <cmath>
#include <random>

namespace
{
using peeltest::Check;

vtkPeelMath::PeelStage StageOf(vtkPeel* peel)
{
  vtkPeelMath::PeelStage stage;
  stage.TemplateToData = vtkPeelMatrix::ToGlm(peel->GetTemplateMatrix());
  stage.DataToTemplate = glm::inverse(stage.TemplateToData);
  vtkImageData* t = peel->GetTemplate();
  int dims[3];
  t->GetDimensions(dims);
  stage.Grid.Values = vtkFloatArray::SafeDownCast(t->GetPointData()->GetScalars())->GetPointer(0);
  stage.Grid.Size = glm::ivec3(dims[0], dims[1], dims[2]);
  return stage;
}

// A smooth volume on [0, 64]^3 with transparent (value < 0.3) pockets, so
// that region 3 falls back to what lies below somewhere.
bool Volume(const glm::dvec3& p, double& v)
{
  if (glm::any(glm::lessThan(p, glm::dvec3(0.0))) ||
    glm::any(glm::greaterThan(p, glm::dvec3(64.0))))
  {
    return false;
  }
  v = 0.5 + 0.5 * std::sin(0.21 * p.x) * std::cos(0.17 * p.y + 0.05 * p.z);
  return true;
}

bool Visible(double v)
{
  return v >= 0.3;
}
}

int TestPeelStack(int, char*[])
{
  vtkNew<vtkTest::ErrorObserver> errors;
  vtkNew<vtkPeelStack> stack;
  stack->AddObserver(vtkCommand::ErrorEvent, errors);
  vtkNew<vtkPeel> a, b;
  // A: a wide peel into the top of the volume; B: a smaller one on the
  // floor of A's opening, reaching below it.
  a->SetSurfacePoint(32, 32, 60);
  a->SetNormal(0, 0, 1);
  a->SetHalfExtents(20, 14, 20);
  a->SetDepth(14);
  a->SetAngle(120);
  const double viewA[3] = { 0.3, -0.2, 0.93 };
  Check(a->UpdateTemplateMatrix(viewA), "A oriented");
  b->SetSurfacePoint(36, 30, 46);
  b->SetNormal(0.1, 0, 1);
  b->SetHalfExtents(10, 8, 10);
  b->SetDepth(8);
  b->SetAngle(100);
  const double viewB[3] = { -0.4, 0.1, 0.9 };
  Check(b->UpdateTemplateMatrix(viewB), "B oriented");

  // API.
  Check(stack->GetNumberOfPeels() == 0 && stack->GetPeel(0) == nullptr, "empty at first");
  Check(stack->AddPeel(a) && stack->AddPeel(b), "two peels added");
  Check(stack->GetPeel(0) == a && stack->GetPeel(1) == b && stack->IndexOf(b) == 1,
    "in the order added");
  Check(!stack->AddPeel(a) && errors->CheckErrorMessage("already applied") == 0,
    "the same peel twice is refused");
  Check(
    !stack->AddPeel(nullptr) && errors->CheckErrorMessage("null") == 0, "a null peel is refused");
  std::vector<vtkSmartPointer<vtkPeel>> more;
  while (stack->GetNumberOfPeels() < vtkPeelStack::GetMaximumNumberOfPeels())
  {
    more.push_back(vtkSmartPointer<vtkPeel>::New());
    stack->AddPeel(more.back());
  }
  auto extra = vtkSmartPointer<vtkPeel>::New();
  Check(!stack->AddPeel(extra) && errors->CheckErrorMessage("the most") == 0 &&
      stack->GetNumberOfPeels() == vtkPeelStack::GetMaximumNumberOfPeels(),
    "beyond the maximum is refused");
  for (auto& peel : more)
  {
    stack->RemovePeel(peel);
  }
  stack->RemovePeel(extra); // not in the stack: nothing happens
  Check(stack->GetNumberOfPeels() == 2, "removed again");
  const vtkMTimeType before = stack->GetMTime();
  b->SetAngle(101);
  Check(stack->GetMTime() > before, "the time follows a peel's angle");
  b->SetAngle(100);

  // Chained bounds: B's flap can carry what A moved; the stack's bounds
  // hold both peels' and are A's and then B's.
  const double volumeBounds[6] = { 0, 64, 0, 64, 0, 64 };
  double ab[6], afterA[6], thenB[6];
  stack->GetPeeledBounds(volumeBounds, ab);
  a->GetPeeledBounds(volumeBounds, afterA);
  b->GetPeeledBounds(afterA, thenB);
  bool same = true;
  for (int i = 0; i < 6; ++i)
  {
    same = same && ab[i] == thenB[i];
  }
  Check(same, "peeled bounds: A's, then B's");

  {
    // The same bounds in another frame of data space. A quarter turn about z
    // (x' = 10 - y, y' = x - 3) takes axis-aligned boxes to axis-aligned
    // boxes: every bound in the frame is the turned data-space bound.
    vtkNew<vtkMatrix4x4> quarter;
    const double rows[16] = { 0, -1, 0, 10, 1, 0, 0, -3, 0, 0, 1, 0, 0, 0, 0, 1 };
    quarter->DeepCopy(rows);
    auto turn = [](const double b[6], double t[6])
    {
      const double turned[6] = { 10 - b[3], 10 - b[2], b[0] - 3, b[1] - 3, b[4], b[5] };
      std::copy(turned, turned + 6, t);
    };
    auto near = [](const double x[6], const double y[6])
    {
      bool close = true;
      for (int i = 0; i < 6; ++i)
      {
        close = close && std::abs(x[i] - y[i]) < 1e-9;
      }
      return close;
    };
    double turnedVolume[6], inFrame[6], expected[6];
    turn(volumeBounds, turnedVolume);
    stack->GetPeeledBounds(turnedVolume, inFrame, quarter);
    turn(ab, expected);
    Check(near(inFrame, expected), "peeled bounds in a frame: the turned data-space bounds");
    double box[6], boxA[6], boxB[6];
    stack->GetTemplateBounds(box, quarter);
    a->GetTemplateBounds(boxA);
    b->GetTemplateBounds(boxB);
    for (int axis = 0; axis < 3; ++axis)
    {
      boxA[2 * axis] = std::min(boxA[2 * axis], boxB[2 * axis]);
      boxA[2 * axis + 1] = std::max(boxA[2 * axis + 1], boxB[2 * axis + 1]);
    }
    turn(boxA, expected);
    Check(near(box, expected), "template bounds in a frame: the turned union of the boxes");
    const double piece[6] = { 20, 40, 20, 40, 30, 50 };
    double need[6], turnedPiece[6], needInFrame[6];
    stack->GetSourceBounds(piece, need);
    turn(piece, turnedPiece);
    stack->GetSourceBounds(turnedPiece, needInFrame, quarter);
    turn(need, expected);
    Check(near(needInFrame, expected), "source bounds in a frame: the turned data-space bounds");
    const std::vector<vtkPeelMath::PeelStage> stages = stack->GetStages();
    const std::vector<vtkPeelMath::PeelStage> moved =
      vtkPeelMath::StagesInFrame(stages, vtkPeelMatrix::ToGlm(quarter));
    double worst = 0.0;
    for (size_t i = 0; i < stages.size(); ++i)
    {
      const glm::dmat4 back =
        glm::inverse(vtkPeelMatrix::ToGlm(quarter)) * moved[i].TemplateToData -
        stages[i].TemplateToData;
      const glm::dmat4 identity =
        moved[i].DataToTemplate * moved[i].TemplateToData - glm::dmat4(1.0);
      for (int c = 0; c < 4; ++c)
      {
        worst = std::max({ worst, glm::length(back[c]), glm::length(identity[c]) });
      }
    }
    Check(
      moved.size() == 2 && worst < 1e-9, "stages in a frame: M' = F M, and M'^-1 is their inverse");
    double none[6];
    vtkNew<vtkPeelStack> empty;
    empty->GetTemplateBounds(none, quarter);
    Check(none[0] > none[1], "no usable peel: empty template bounds");
  }
  std::vector<std::string> problems;
  Check(stack->GetStages(&problems).size() == 2 && problems.empty(), "two usable stages");

  // The rule, against the nested one-peel evaluation.
  const vtkPeelMath::PeelStage stages[2] = { StageOf(a), StageOf(b) };
  const double empty = -1.0;
  for (bool smooth : { false, true })
  {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coordinate(0.0, 64.0);
    int points = 0, differing = 0, inB = 0, displaced = 0, layered = 0, orderMatters = 0;
    int outside = 0, outsideDiffer = 0;
    for (int i = 0; i < 200000; ++i)
    {
      const glm::dvec3 p(coordinate(random), coordinate(random), 28.0 + 0.56 * coordinate(random));
      vtkPeelMath::SampleSource stackSource;
      const double value =
        vtkPeelMath::SamplePeeledStack(p, stages, 2, empty, Volume, Visible, &stackSource, smooth);
      // B reading the volume as A leaves it.
      auto peeledByA = [&](const glm::dvec3& q, double& v)
      {
        vtkPeelMath::SampleSource s;
        v = vtkPeelMath::SamplePeeled(q, stages[0].DataToTemplate, stages[0].TemplateToData,
          stages[0].Grid, empty, Volume, Visible, &s, smooth);
        return s != vtkPeelMath::SampleSource::Empty;
      };
      vtkPeelMath::SampleSource nestedSource;
      const double nested = vtkPeelMath::SamplePeeled(p, stages[1].DataToTemplate,
        stages[1].TemplateToData, stages[1].Grid, empty, peeledByA, Visible, &nestedSource, smooth);
      // The nested source says Direct where only A displaced: compare the
      // values, and the emptiness.
      ++points;
      differing += value != nested ||
        (stackSource == vtkPeelMath::SampleSource::Empty) !=
          (nestedSource == vtkPeelMath::SampleSource::Empty);
      const glm::dvec3 ub = glm::dvec3(stages[1].DataToTemplate * glm::dvec4(p, 1.0));
      const glm::dvec3 ua = glm::dvec3(stages[0].DataToTemplate * glm::dvec4(p, 1.0));
      inB += vtkPeelMath::InBox(ub) && vtkPeelMath::InBox(ua);
      displaced += stackSource == vtkPeelMath::SampleSource::Displaced;
      // Region 3 of B whose flap shows nothing: what lies below shows.
      glm::dvec3 d;
      int region;
      if (vtkPeelMath::InBox(ub))
      {
        vtkPeelMath::FetchTemplate(stages[1].Grid, ub, d, region);
        layered += region == vtkPeelMath::FlapOver;
      }
      const vtkPeelMath::PeelStage swapped[2] = { stages[1], stages[0] };
      const double reversed =
        vtkPeelMath::SamplePeeledStack(p, swapped, 2, empty, Volume, Visible, nullptr, smooth);
      orderMatters += reversed != value;
      if (!vtkPeelMath::InBox(ua) && !vtkPeelMath::InBox(ub))
      {
        double v;
        ++outside;
        outsideDiffer += !Volume(p, v) ? value != empty : value != v;
      }
    }
    std::cout << (smooth ? "smooth" : "binary") << " regions: " << points << " points, "
              << differing << " differ from B(A(f)); " << inB << " in both boxes, " << displaced
              << " displaced, " << layered << " in B's region 3; the order changes " << orderMatters
              << "; " << outside << " in no box, " << outsideDiffer << " not f(p)\n";
    Check(differing == 0, "the stack is B applied to what A leaves");
    Check(inB > 1000 && displaced > 1000 && layered > 100, "the cloud covers the overlap");
    Check(orderMatters > 100, "the order matters where the boxes overlap");
    Check(outside > 1000 && outsideDiffer == 0, "a point in no box reads the volume");
  }

  stack->RemoveAllPeels();
  Check(stack->GetNumberOfPeels() == 0, "all removed");
  stack->SetPeel(a);
  Check(stack->GetNumberOfPeels() == 1 && stack->GetPeel(0) == a, "SetPeel: just that peel");
  stack->SetPeel(nullptr);
  Check(stack->GetNumberOfPeels() == 0, "SetPeel(nullptr): none");
  return peeltest::Result();
}
