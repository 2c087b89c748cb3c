// The API-sequence fuzzer's steps that interact: widget clicks, drags, keys
// and animations, picks, the deform filter and the automatic placement
// (the definitions of World's members; included by PeelApiFuzzWorld.h).
#ifndef PeelApiFuzzWidgetSteps_h
#define PeelApiFuzzWidgetSteps_h

namespace peelfuzz
{
inline bool World::WidgetStep(const Tokens& t)
{
  WindowSlot* slot = this->Window(t.I(1));
  if (!slot)
    return false;
  const std::string& op = t.S(2);
  if (op == "new")
  {
    VolumeSlot* v = this->Volume(t.I(3));
    if (!v)
      return false;
    if (slot->Widget)
      slot->Widget->SetEnabled(0);
    slot->Interactor = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
    slot->Interactor->SetRenderWindow(slot->Window);
    slot->Representation = vtkSmartPointer<vtkPeelRepresentation>::New();
    if (v->Mapper->GetNumberOfPeels() > 0)
      slot->Representation->SetPeel(v->Mapper->GetPeel(0));
    else
      v->Mapper->SetPeel(slot->Representation->GetPeel());
    slot->Representation->SetVolume(v->Volume);
    slot->Representation->SetRenderer(slot->Renderer);
    slot->Widget = vtkSmartPointer<vtkPeelWidget>::New();
    slot->Widget->SetInteractor(slot->Interactor);
    slot->Widget->SetRepresentation(slot->Representation);
    slot->Widget->SetEnabled(1);
    return true;
  }
  vtkPeelRepresentation* rep = slot->Representation;
  vtkRenderWindowInteractor* iren = slot->Interactor;
  if (!rep)
    return false;
  if (op == "click")
    rep->Click(t.I(3), t.I(4), t.I(5) != 0);
  else if (op == "drag")
  {
    iren->SetEventInformation(t.I(3), t.I(4), 0, 0);
    iren->InvokeEvent(vtkCommand::LeftButtonPressEvent);
    iren->SetEventInformation((t.I(3) + t.I(5)) / 2, (t.I(4) + t.I(6)) / 2, 0, 0);
    iren->InvokeEvent(vtkCommand::MouseMoveEvent);
    iren->SetEventInformation(t.I(5), t.I(6), 0, 0);
    iren->InvokeEvent(vtkCommand::MouseMoveEvent);
    iren->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
  }
  else if (op == "key")
  {
    iren->SetKeyEventInformation(0, 0, 0, 0, t.S(3).c_str());
    iren->InvokeEvent(vtkCommand::KeyPressEvent);
    iren->InvokeEvent(vtkCommand::CharEvent);
    iren->InvokeEvent(vtkCommand::KeyReleaseEvent);
  }
  else if (op == "animate")
  {
    rep->StartAnimation(0.0);
    rep->AdvanceAnimation(t.D(3));
    slot->Widget->Animate();
  }
  else if (op == "StepAngle")
    rep->StepAngle(t.D(3));
  else if (op == "StepDepth")
    rep->StepDepth(t.D(3));
  else if (op == "PlaceWidget")
  {
    double bounds[6];
    for (int i = 0; i < 6; ++i)
      bounds[i] = t.D(3 + i);
    rep->PlaceWidget(bounds);
  }
  else if (op == "multiple")
    rep->SetMultiplePeels(t.I(3) != 0);
  else if (op == "threshold")
    rep->SetPickOpacityThreshold(t.D(3));
  else if (op == "remove")
    rep->RemoveSelectedPeel();
  else
    throw Failure{ "unknown rep step: " + op };
  return true;
}

inline bool World::PickStep(const Tokens& t)
{
  WindowSlot* slot = this->Window(t.I(1));
  if (!slot)
    return false;
  int hit = 0;
  if (t.S(4) == "segment")
  {
    // The display position's near and far points, homogeneous, as a
    // server-side pick gives them (Pick3DPoint reads four coordinates).
    double ends[2][4];
    for (int end = 0; end < 2; ++end)
    {
      slot->Renderer->SetDisplayPoint(t.I(2), t.I(3), end);
      slot->Renderer->DisplayToWorld();
      const double* w = slot->Renderer->GetWorldPoint();
      for (int i = 0; i < 4; ++i)
      {
        ends[end][i] = i < 3 && w[3] != 0.0 ? w[i] / w[3] : 1.0;
      }
    }
    hit = this->Picker->Pick3DPoint(ends[0], ends[1], slot->Renderer);
  }
  else
  {
    hit = this->Picker->Pick(t.I(2), t.I(3), 0.0, slot->Renderer);
  }
  // A hit in data coordinates is a finite point and a unit normal.
  double point[3] = { 0, 0, 0 }, normal[3] = { 0, 0, 1 };
  if (hit && this->Picker->GetPickInDataCoordinates(point, normal))
  {
    const double length =
      std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    if (!std::isfinite(point[0] + point[1] + point[2]) || !(std::abs(length - 1.0) < 1e-9))
    {
      throw Failure{ "a pick in data coordinates is not a finite point and a unit normal" };
    }
  }
  return true;
}

inline bool World::DeformStep(const Tokens& t)
{
  vtkImageData* image = this->Image(t.I(1));
  vtkPeel* peel = this->Peel(t.I(2));
  if (!image || !peel)
    return false;
  vtkNew<vtkPeelDeformFilter> deform;
  deform->SetInputData(image);
  deform->SetPeel(peel);
  deform->SetSubdivision(t.I(3));
  // Small outputs keep a run fast; a tenth token sets the limit (0: the
  // filter's default).
  if (t.Size() < 10)
    deform->SetMaximumNumberOfPoints(1 << 17);
  else if (t.D(9) >= 1)
    deform->SetMaximumNumberOfPoints(static_cast<vtkIdType>(std::min(t.D(9), 1e18)));
  deform->SetViewVector(t.D(4), t.D(5), t.D(6));
  deform->SetAlignment(t.I(7));
  deform->SetFeatureMask(this->Image(t.I(8)));
  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkPeelTransferFunctionPresets::FillPhantom(color, opacity);
  deform->SetScalarOpacity(opacity);
  // An eleventh token asks for the material mask.
  deform->SetGenerateMaterialMask(t.Size() > 10 && t.I(10) != 0);
  deform->Update();
  this->CheckInputs();
  vtkImageData* output = deform->GetOutput();
  vtkDataArray* in = image->GetPointData()->GetScalars();
  vtkDataArray* out = output->GetPointData()->GetScalars();
  if (out && in && output->GetNumberOfPoints() > 0 &&
    out->GetNumberOfComponents() != in->GetNumberOfComponents())
  {
    throw Failure{ "the deform filter's output has another number of components than its input" };
  }
  if (deform->GetGenerateMaterialMask() && output->GetNumberOfPoints() > 0)
  {
    // One value per output point, each 0 (empty) or 1 (material).
    auto* mask = vtkUnsignedCharArray::SafeDownCast(
      output->GetPointData()->GetArray(deform->GetMaterialMaskArrayName()));
    bool valid = mask && mask->GetNumberOfTuples() == output->GetNumberOfPoints();
    for (vtkIdType i = 0; valid && i < mask->GetNumberOfTuples(); ++i)
    {
      valid = mask->GetValue(i) <= 1;
    }
    if (!valid)
    {
      throw Failure{ "the deform filter's material mask is not one 0 or 1 per point" };
    }
  }
  return true;
}

inline bool World::PlaceStep(const Tokens& t)
{
  WindowSlot* slot = this->Window(t.I(1));
  VolumeSlot* v = this->Volume(t.I(2));
  vtkPeel* peel = this->Peel(t.I(3));
  if (!slot || !v || !peel)
    return false;
  if (!slot->Placement)
    slot->Placement = vtkSmartPointer<vtkPeelFeaturePlacement>::New();
  vtkPeelFeaturePlacement* placement = slot->Placement;
  placement->SetLabelImage(this->Image(t.I(4)));
  placement->SetLabel(t.I(5));
  placement->SetSurfaceImage(vtkImageData::SafeDownCast(v->Mapper->GetInput()));
  placement->SetSurfaceValue(25.0);
  placement->SetPeel(peel);
  placement->SetRenderer(slot->Renderer);
  placement->SetProp(v->Volume);
  placement->SetRayResolution(16);
  placement->SetCenterMode(t.I(7));
  placement->SetAutoUpdate(t.I(6) != 0);
  placement->Update();
  this->CheckInputs();
  return true;
}
}

#endif
