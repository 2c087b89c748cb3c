// A stack's membership (vtkPeelStack::MembershipChangedEvent and
// GetMembershipTime) and its owners (vtkPeelDeformFilter::SetPeels):
//  - the event fires, and the membership time rises, once for each change of
//    membership (add, remove, remove all, SetPeel), and never for a refused
//    add, a removal of a peel not held, a SetPeel that changes nothing, or a
//    peel that is moved or turned (which still changes GetMTime);
//  - two filters that share a stack both follow it: a peel added through one
//    is applied by the other, whose output then changes; a filter given
//    another stack no longer follows the first; SetPeels(nullptr) gives a
//    new empty stack.
#include "PeelTestCheck.h"
#include "vtkPeel.h"
#include "vtkPeelDeformFilter.h"
#include "vtkPeelPhantomSource.h"
#include "vtkPeelStack.h"
#include "vtkTestErrorObserver.h"

#include "vtkCallbackCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"

namespace
{
using peeltest::Check;

bool Differs(vtkImageData* x, vtkImageData* y)
{
  vtkDataArray* u = x->GetPointData()->GetScalars();
  vtkDataArray* v = y->GetPointData()->GetScalars();
  if (u->GetNumberOfTuples() != v->GetNumberOfTuples())
  {
    return true;
  }
  for (vtkIdType i = 0; i < u->GetNumberOfTuples(); ++i)
  {
    if (u->GetComponent(i, 0) != v->GetComponent(i, 0))
    {
      return true;
    }
  }
  return false;
}
}

int TestPeelStackMembership(int, char*[])
{
  vtkNew<vtkPeelStack> stack;
  vtkNew<vtkTest::ErrorObserver> errors;
  stack->AddObserver(vtkCommand::ErrorEvent, errors);
  int events = 0;
  vtkNew<vtkCallbackCommand> counter;
  counter->SetClientData(&events);
  counter->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
  stack->AddObserver(vtkPeelStack::MembershipChangedEvent, counter);
  vtkNew<vtkPeel> a, b;
  a->SetSurfacePoint(24, 24, 40);
  b->SetSurfacePoint(30, 20, 40);

  vtkMTimeType membership = stack->GetMembershipTime();
  auto changed = [&](int expectedEvents)
  {
    const bool rose = stack->GetMembershipTime() > membership;
    membership = stack->GetMembershipTime();
    return rose && events == expectedEvents;
  };
  auto unchanged = [&](int expectedEvents)
  { return stack->GetMembershipTime() == membership && events == expectedEvents; };

  Check(stack->AddPeel(a) && changed(1), "AddPeel: one event");
  Check(!stack->AddPeel(a) && unchanged(1), "a refused AddPeel: no event");
  Check(!stack->AddPeel(nullptr) && unchanged(1), "AddPeel(nullptr): no event");
  errors->Clear();
  stack->RemovePeel(b);
  Check(unchanged(1), "removing a peel not held: no event");
  stack->SetPeel(a);
  Check(unchanged(1), "SetPeel of the only peel: no event");
  const vtkMTimeType before = stack->GetMTime();
  a->SetAngle(45.0);
  a->SetSurfacePoint(25, 24, 40);
  a->SetHalfExtents(8, 7, 6);
  Check(unchanged(1) && stack->GetMTime() > before,
    "moving and turning a peel: the stack's time rises, its membership's does not");
  Check(stack->AddPeel(b) && changed(2), "a second AddPeel: one event");
  stack->RemovePeel(a);
  Check(changed(3) && stack->GetPeel(0) == b, "RemovePeel: one event");
  stack->SetPeel(a);
  Check(changed(4) && stack->GetNumberOfPeels() == 1 && stack->GetPeel(0) == a, "SetPeel: one");
  stack->RemoveAllPeels();
  Check(changed(5), "RemoveAllPeels: one event");
  stack->RemoveAllPeels();
  Check(unchanged(5), "RemoveAllPeels on an empty stack: no event");

  // Two filters sharing the stack.
  vtkNew<vtkPeelPhantomSource> phantom;
  phantom->SetDimensions(48, 48, 48);
  vtkNew<vtkPeelDeformFilter> first, second;
  for (vtkPeelDeformFilter* deform : { first.Get(), second.Get() })
  {
    deform->SetInputConnection(phantom->GetOutputPort(0));
    deform->SetPeels(stack);
    Check(deform->GetPeels() == stack, "SetPeels shares the stack");
  }
  second->Update();
  vtkNew<vtkImageData> plain;
  plain->DeepCopy(second->GetOutput());
  const vtkMTimeType secondTime = second->GetMTime();
  a->SetAngle(120.0);
  a->SetDepth(6.0);
  first->AddPeel(a);
  Check(stack->GetNumberOfPeels() == 1 && second->GetNumberOfPeels() == 1 &&
      second->GetPeel() == a && second->GetMTime() > secondTime,
    "a peel added through one filter is the other's");
  second->Update();
  Check(Differs(second->GetOutput(), plain), "the other filter applies it");

  vtkNew<vtkPeelStack> other;
  second->SetPeels(other);
  const vtkMTimeType alone = second->GetMTime();
  first->AddPeel(b);
  a->SetAngle(100.0);
  Check(second->GetMTime() == alone && second->GetNumberOfPeels() == 0,
    "a filter given another stack no longer follows the first");
  second->SetPeels(nullptr);
  Check(second->GetPeels() && second->GetPeels() != other && second->GetNumberOfPeels() == 0 &&
      second->GetMTime() > alone,
    "SetPeels(nullptr): a new empty stack");
  return peeltest::Result();
}
