// Peels a volume interactively with vtkPeelWidget: the C++ twin of
// Examples/Python/PeelViewer.py.
//
//   PeelViewer [--input head.nii.gz] [--angle 110] [--size 600 600]
//   PeelViewer --offscreen --output peel.png
//
// With no --input it shows the embedded default data, the phantom of
// vtkPeelPhantomSource; --input takes a NIfTI volume (with Debian's
// mricron-data, /usr/share/mricron/templates/ch2.nii.gz). The viewer opens
// with the peel placed where a click at the window centre places it. Left
// click on the volume places the peel, a left drag on the blue box scales
// it, Up / Down change the angle, + / - the depth, "a" animates the opening,
// "b" shows or hides the box, "s" saves a screenshot; the two sliders set
// the angle and the depth and follow the keys. --offscreen renders the
// initial view to --output and exits. Needs an X display (xvfb-run).
#include "vtkCamera.h"
#include "vtkCommand.h"
#include "vtkCoordinate.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPeel.h"
#include "vtkPeelPhantomSource.h"
#include "vtkPeelRepresentation.h"
#include "vtkPeelTransferFunctionPresets.h"
#include "vtkPeelVolumeMapper.h"
#include "vtkPeelWidget.h"
#include "vtkPointData.h"
#include "vtkProperty2D.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSliderRepresentation2D.h"
#include "vtkSliderWidget.h"
#include "vtkSmartPointer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace
{
struct Options
{
  std::string Input;
  std::string Output;
  bool Offscreen = false;
  double Angle = 110.0;
  int Size[2] = { 600, 600 };
  int Dimensions = 96;
  bool Help = false;
};

void PrintUsage(std::ostream& os, const char* program)
{
  os << "usage: " << program
     << " [--input file.nii.gz] [--output out.png] [--offscreen] [--angle deg]\n"
        "       [--size W H] [--dimensions N]\n"
        "  --input       NIfTI volume (default: the built-in phantom)\n"
        "  --output      with --offscreen: the PNG to write (required); otherwise the\n"
        "                base name of the numbered screenshots \"s\" saves\n"
        "                (default peelviewer.png: peelviewer-000.png, ...)\n"
        "  --offscreen   render the initial view to --output and exit\n"
        "  --angle       initial peel angle, 0 to 180 degrees (default 110)\n"
        "  --size        window size in pixels (default 600 600)\n"
        "  --dimensions  phantom voxels per axis (default 96)\n";
}

// Whole-string conversions: "12abc" is an error, not 12.
bool ToDouble(const char* text, double& value)
{
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text, &end);
  return end != text && *end == '\0' && errno == 0;
}

bool ToInt(const char* text, int& value)
{
  char* end = nullptr;
  errno = 0;
  const long parsed = std::strtol(text, &end, 10);
  value = static_cast<int>(parsed);
  return end != text && *end == '\0' && errno == 0 && parsed == value;
}

// Returns false (after printing why) on any unknown or malformed option.
bool ParseOptions(int argc, char* argv[], Options& options)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const int left = argc - i - 1;
    bool ok = true;
    if (arg == "--help" || arg == "-h")
    {
      options.Help = true;
      return true;
    }
    if (arg == "--offscreen")
    {
      options.Offscreen = true;
    }
    else if ((arg == "--input" || arg == "--output") && left >= 1)
    {
      (arg == "--input" ? options.Input : options.Output) = argv[++i];
    }
    else if (arg == "--angle" && left >= 1)
    {
      ok = ToDouble(argv[++i], options.Angle) && options.Angle >= 0.0 && options.Angle <= 180.0;
    }
    else if (arg == "--size" && left >= 2)
    {
      ok = ToInt(argv[i + 1], options.Size[0]) && ToInt(argv[i + 2], options.Size[1]) &&
        options.Size[0] >= 16 && options.Size[1] >= 16;
      i += 2;
    }
    else if (arg == "--dimensions" && left >= 1)
    {
      ok = ToInt(argv[++i], options.Dimensions) && options.Dimensions >= 16;
    }
    else
    {
      std::cerr << "error: unknown option or missing value: " << arg << "\n";
      return false;
    }
    if (!ok)
    {
      std::cerr << "error: bad value for " << arg << "\n";
      return false;
    }
  }
  if (options.Offscreen && options.Output.empty())
  {
    std::cerr << "error: --offscreen needs --output\n";
    return false;
  }
  // Checked before the slow part; VTK's own message for a missing folder is
  // "Ran out of disk space".
  if (!options.Output.empty())
  {
    const std::filesystem::path folder = std::filesystem::absolute(options.Output).parent_path();
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec))
    {
      std::cerr << "error: --output: no such directory: " << folder.string() << "\n";
      return false;
    }
  }
  return true;
}

// Collects the reasons of VTK errors instead of letting VTK print them with
// a pipeline dump: a damaged file then gives one clear line.
class ErrorCollector : public vtkCommand
{
public:
  static ErrorCollector* New() { return new ErrorCollector; }

  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    std::string message = callData ? static_cast<const char*>(callData) : "";
    while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
    {
      message.pop_back();
    }
    // VTK's messages end with "<class> (<address>): <reason>".
    const std::size_t line = message.rfind('\n');
    message = line == std::string::npos ? message : message.substr(line + 1);
    const std::size_t reason = message.find("): ");
    this->Messages.push_back(reason == std::string::npos ? message : message.substr(reason + 3));
  }

  std::vector<std::string> Messages;
};

// The volume in a NIfTI file, or null with the reason in error.
vtkSmartPointer<vtkImageData> ReadVolume(const std::string& path, std::string& error)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
  {
    error = "input file not found: " + path;
    return nullptr;
  }
  vtkNew<vtkNIFTIImageReader> reader;
  if (!reader->CanReadFile(path.c_str()))
  {
    error = "not a NIfTI file VTK can read: " + path;
    return nullptr;
  }
  reader->SetFileName(path.c_str());
  vtkNew<ErrorCollector> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->Update();
  if (reader->GetErrorCode() != 0 || !errors->Messages.empty())
  {
    error = "could not read " + path + ": " +
      (errors->Messages.empty() ? std::string("read failed") : errors->Messages.front());
    return nullptr;
  }
  vtkImageData* image = reader->GetOutput();
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (image->GetNumberOfPoints() == 0 || !scalars)
  {
    error = "could not read a volume from " + path;
    return nullptr;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    error = path + " has " + std::to_string(scalars->GetNumberOfComponents()) +
      " components; the peel needs a scalar volume";
    return nullptr;
  }
  return image;
}

// Half the smallest side of the volume's bounds: the scale of the peel.
double HalfSize(vtkImageData* image)
{
  const double* b = image->GetBounds();
  return std::min({ b[1] - b[0], b[3] - b[2], b[5] - b[4] }) / 2.0;
}

// The camera of RenderPeel.py: the volume from the front, turned a little.
void SetUpCamera(vtkRenderer* renderer, vtkImageData* image)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  const double* center = image->GetCenter();
  camera->SetFocalPoint(center[0], center[1], center[2]);
  camera->SetPosition(center[0], center[1] - 1.0, center[2]);
  camera->SetViewUp(0.0, 0.0, 1.0);
  renderer->ResetCamera();
  camera->Azimuth(25.0);
  camera->Elevation(30.0);
  camera->OrthogonalizeViewUp();
  camera->Zoom(1.3);
  renderer->ResetCameraClippingRange();
}

// The key and mouse bindings in the top left corner.
vtkSmartPointer<vtkTextActor> MakeHelpText(int height)
{
  auto text = vtkSmartPointer<vtkTextActor>::New();
  text->SetInput("click: place peel\n"
                 "drag blue box: scale\n"
                 "drag: rotate camera\n"
                 "Up/Down: angle  +/-: depth\n"
                 "a: animate  b: box\n"
                 "s: screenshot  q: quit");
  vtkTextProperty* property = text->GetTextProperty();
  // Pixels, so keep the six lines within about a third of the window.
  property->SetFontSize(std::max(9, std::min(16, height / 28)));
  property->SetColor(0.9, 0.9, 0.8);
  property->SetVerticalJustificationToTop();
  text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  text->GetPositionCoordinate()->SetValue(0.02, 0.98);
  return text;
}

// A horizontal slider along the bottom, from x0 to x1 (normalized).
vtkSmartPointer<vtkSliderWidget> MakeSlider(vtkRenderWindowInteractor* interactor,
  const char* title, double low, double high, double value, double x0, double x1)
{
  vtkNew<vtkSliderRepresentation2D> rep;
  rep->SetMinimumValue(low);
  rep->SetMaximumValue(high);
  rep->SetValue(value);
  rep->SetTitleText(title);
  rep->SetLabelFormat(high - low >= 20.0 ? "%.0f" : "%.1f");
  rep->GetPoint1Coordinate()->SetCoordinateSystemToNormalizedDisplay();
  rep->GetPoint1Coordinate()->SetValue(x0, 0.08);
  rep->GetPoint2Coordinate()->SetCoordinateSystemToNormalizedDisplay();
  rep->GetPoint2Coordinate()->SetValue(x1, 0.08);
  rep->SetSliderLength(0.03);
  rep->SetSliderWidth(0.03);
  rep->SetTubeWidth(0.008);
  rep->SetEndCapLength(0.01);
  rep->SetEndCapWidth(0.03);
  rep->SetTitleHeight(0.035);
  rep->SetLabelHeight(0.035);
  rep->GetSliderProperty()->SetColor(1.0, 0.8, 0.2);
  rep->GetSelectedProperty()->SetColor(1.0, 0.4, 0.2);
  auto widget = vtkSmartPointer<vtkSliderWidget>::New();
  widget->SetInteractor(interactor);
  widget->SetRepresentation(rep);
  widget->SetAnimationModeToJump();
  // Above the peel widget (priority 0.5): a press on a slider is the
  // slider's, never a click that places the peel behind it.
  widget->SetPriority(0.6f);
  return widget;
}

// Places the peel as a click at the window centre would, at the angle.
// Returns whether a surface was hit; if not, the peel stays where
// vtkPeelRepresentation::PlaceWidget puts it (top centre of the volume).
bool PlaceInitialPeel(
  vtkPeelRepresentation* rep, vtkRenderWindow* window, vtkImageData* image, double angle)
{
  vtkPeel* peel = rep->GetPeel();
  double bounds[6];
  image->GetBounds(bounds);
  rep->PlaceWidget(bounds);
  // The proportions RenderPeel.py uses, the thesis's (0.6, 0.5, 0.6).
  const double half = HalfSize(image);
  peel->SetHalfExtents(0.6 * half, 0.5 * half, 0.6 * half);
  peel->SetDepth(0.4 * half);
  const int* size = window->GetSize();
  const bool hit = rep->PlaceAtDisplayPosition(size[0] / 2, size[1] / 2);
  peel->SetAngle(angle);
  return hit;
}

// Writes what the window shows to a PNG; returns the absolute path, or an
// empty string when the file could not be written.
std::string WritePng(vtkRenderWindow* window, const std::string& path)
{
  const std::string absolute = std::filesystem::absolute(path).string();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff(); // re-renders into the back buffer: no stale frame
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(absolute.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  return writer->GetErrorCode() == 0 ? absolute : std::string();
}

// base's name with the first unused number: peelviewer-000.png, ...
std::string NextScreenshotPath(const std::string& base)
{
  const std::filesystem::path path(base);
  const std::string ext = path.has_extension() ? path.extension().string() : ".png";
  const std::string stem = (path.parent_path() / path.stem()).string();
  for (int number = 0;; ++number)
  {
    char suffix[16];
    std::snprintf(suffix, sizeof(suffix), "-%03d", number);
    const std::string candidate = stem + suffix + ext;
    std::error_code ec;
    if (!std::filesystem::exists(candidate, ec))
    {
      return candidate;
    }
  }
}

// Keeps the peel and the two sliders in sync, both ways, and saves
// screenshots on "s".
class ViewerCallbacks
{
public:
  vtkPeel* Peel = nullptr;
  vtkSliderRepresentation2D* AngleRep = nullptr;
  vtkSliderRepresentation2D* DepthRep = nullptr;
  vtkRenderWindow* Window = nullptr;
  std::string ScreenshotBase;

  // Slider to peel; the slider widget renders afterwards.
  void OnAngleSlider(vtkObject*, unsigned long, void*)
  {
    this->Peel->SetAngle(this->AngleRep->GetValue());
  }

  void OnDepthSlider(vtkObject*, unsigned long, void*)
  {
    this->Peel->SetDepth(this->DepthRep->GetValue());
  }

  // Keys and animation to sliders; the peel widget renders afterwards.
  void OnPeelChanged(vtkObject*, unsigned long, void*)
  {
    this->AngleRep->SetValue(this->Peel->GetAngle());
    // "+" may go past the slider's end: widen it rather than show a value
    // the peel does not have.
    if (this->Peel->GetDepth() > this->DepthRep->GetMaximumValue())
    {
      this->DepthRep->SetMaximumValue(this->Peel->GetDepth());
    }
    this->DepthRep->SetValue(this->Peel->GetDepth());
  }

  // "s" saves a screenshot. The peel widget's keys (Up, Down, plus, minus,
  // "a", "b") are its own; "s" is not one of them, so it reaches us too.
  void OnKeyPress(vtkObject* caller, unsigned long, void*)
  {
    auto* interactor = static_cast<vtkRenderWindowInteractor*>(caller);
    const char* key = interactor->GetKeySym();
    if (key && std::string(key) == "s")
    {
      const std::string path = NextScreenshotPath(this->ScreenshotBase);
      const std::string written = WritePng(this->Window, path);
      if (written.empty())
      {
        std::cerr << "error: could not write " << path << "\n";
      }
      else
      {
        std::cout << "wrote " << written << std::endl;
      }
    }
  }
};
}

int main(int argc, char* argv[])
{
  Options options;
  if (!ParseOptions(argc, argv, options))
  {
    PrintUsage(std::cerr, argv[0]);
    return EXIT_FAILURE;
  }
  if (options.Help)
  {
    PrintUsage(std::cout, argv[0]);
    return EXIT_SUCCESS;
  }
  // Before the widgets that call it, so that it outlives them.
  ViewerCallbacks callbacks;

  vtkNew<vtkVolumeProperty> property;
  vtkSmartPointer<vtkImageData> image;
  if (!options.Input.empty())
  {
    std::string error;
    image = ReadVolume(options.Input, error);
    if (!image)
    {
      std::cerr << "error: " << error << "\n";
      return EXIT_FAILURE;
    }
    double range[2];
    image->GetScalarRange(range);
    vtkPeelTransferFunctionPresets::ApplyMRI(property, range[0], range[1]);
  }
  else
  {
    vtkNew<vtkPeelPhantomSource> phantom;
    phantom->SetDimensions(options.Dimensions, options.Dimensions, options.Dimensions);
    phantom->Update();
    image = phantom->GetDensityOutput();
    vtkPeelTransferFunctionPresets::ApplyPhantom(property);
  }

  vtkNew<vtkPeelVolumeMapper> mapper;
  mapper->SetInputData(image);
  // A fixed step, as RenderPeel.py takes: VTK's automatic adjustment would
  // coarsen the rays while dragging and make the cut surfaces flicker.
  mapper->SetAutoAdjustSampleDistances(0);
  const double* spacing = image->GetSpacing();
  mapper->SetSampleDistance(0.5 * std::min({ spacing[0], spacing[1], spacing[2] }));
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(0.1, 0.1, 0.15);
  SetUpCamera(renderer, image);

  vtkNew<vtkRenderWindow> window;
  window->SetSize(options.Size[0], options.Size[1]);
  window->SetWindowName("PeelAway viewer");
  window->SetOffScreenRendering(options.Offscreen ? 1 : 0);
  window->AddRenderer(renderer);
  renderer->AddViewProp(MakeHelpText(options.Size[1]));

  // Widgets need an interactor even offscreen, where its loop never runs.
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  // Not the default vtkInteractorStyleSwitch: its "a" would switch the mouse
  // to moving the volume while the peel widget animates.
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  interactor->SetInteractorStyle(style);

  const double half = HalfSize(image);
  vtkSmartPointer<vtkSliderWidget> angleSlider =
    MakeSlider(interactor, "angle", 0.0, 180.0, options.Angle, 0.05, 0.45);
  vtkSmartPointer<vtkSliderWidget> depthSlider =
    MakeSlider(interactor, "depth", 0.0, half, 0.4 * half, 0.55, 0.95);
  angleSlider->EnabledOn();
  depthSlider->EnabledOn();

  vtkNew<vtkPeelWidget> peelWidget;
  peelWidget->SetInteractor(interactor);
  peelWidget->SetDepthStep(half / 20.0);
  vtkPeelRepresentation* rep = peelWidget->GetPeelRepresentation();
  rep->SetVolume(volume);
  rep->SetRenderer(renderer);
  mapper->SetPeel(rep->GetPeel());
  peelWidget->EnabledOn();

  // The first render has no peel and no outline: the centre pick must see
  // the unpeeled surface, as a click on a fresh view would.
  mapper->PeelEnabledOff();
  rep->OutlineVisibilityOff();
  window->Render();
  if (!PlaceInitialPeel(rep, window, image, options.Angle))
  {
    std::cerr << "warning: no surface under the window centre; the peel starts on top\n";
  }
  mapper->PeelEnabledOn();
  rep->OutlineVisibilityOn();

  callbacks.Peel = rep->GetPeel();
  callbacks.AngleRep = vtkSliderRepresentation2D::SafeDownCast(angleSlider->GetRepresentation());
  callbacks.DepthRep = vtkSliderRepresentation2D::SafeDownCast(depthSlider->GetRepresentation());
  callbacks.Window = window;
  callbacks.ScreenshotBase = options.Output.empty() ? "peelviewer.png" : options.Output;
  angleSlider->AddObserver(
    vtkCommand::InteractionEvent, &callbacks, &ViewerCallbacks::OnAngleSlider);
  depthSlider->AddObserver(
    vtkCommand::InteractionEvent, &callbacks, &ViewerCallbacks::OnDepthSlider);
  peelWidget->AddObserver(
    vtkCommand::InteractionEvent, &callbacks, &ViewerCallbacks::OnPeelChanged);
  callbacks.OnPeelChanged(nullptr, vtkCommand::InteractionEvent, nullptr);
  window->Render();

  if (options.Offscreen)
  {
    const std::string written = WritePng(window, options.Output);
    if (written.empty())
    {
      std::cerr << "error: could not write " << options.Output << "\n";
      return EXIT_FAILURE;
    }
    std::cout << "wrote " << written << "\n";
    return EXIT_SUCCESS;
  }

  interactor->AddObserver(vtkCommand::KeyPressEvent, &callbacks, &ViewerCallbacks::OnKeyPress);
  interactor->Initialize();
  interactor->Start();
  return EXIT_SUCCESS;
}
