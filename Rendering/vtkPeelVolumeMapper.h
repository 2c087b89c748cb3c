/**
 * @class   vtkPeelVolumeMapper
 * @brief   GPU ray caster that renders view-dependent peel-aways
 *
 * vtkPeelVolumeMapper is a vtkOpenGLGPUVolumeRayCastMapper that renders a
 * volume with a peel (vtkPeel) cut and folded away: the outer layers are
 * lifted like a flap of skin that stays visible next to the opening and, in
 * the peel's ViewDependent mode, always bends away from the viewer.
 *
 * It injects the template-aware sampling function of docs/DESIGN.md §3.3 into
 * VTK's ray caster through the volume's shader property: every volume fetch,
 * including the central differences of the gradient, goes through the peel
 * template, so cut surfaces are shaded by their own normals. Rays run through
 * the union of the volume box and the template box (flap material rotated
 * outside the volume is drawn) and skip the empty gap between the two.
 * Angle, placement and orientation are uniforms and texture uploads:
 * changing them never rebuilds the shader. Without a peel, or with
 * PeelEnabled off, the shader is the stock one, byte for byte. Several peels
 * can be rendered at once (AddPeel), each with its own placement, angle,
 * orientation and template.
 *
 * An image with a direction matrix is drawn as the axis-aligned image that
 * a vtkVolume UserMatrix holding the direction and origin places (the
 * mapper folds the direction into the matrix it draws with; the input and
 * the volume are not changed), which VTK 9.1's own ray caster does not do;
 * cropping planes are then given along the image's index axes (origin +
 * index * spacing), as VTK's ray caster reads them.
 *
 * Supported: vtkImageData of one to four components (independent, or
 * dependent LA and RGBA, every component read at the same source) with
 * composite, maximum, minimum or average intensity, additive, isosurface
 * or slice blending (empty space takes no part in a reduction, as samples
 * the stock mapper's mask input masks out), 1D and 2D transfer functions,
 * gradient opacity, jittering, cropping and clipping planes, and a binary
 * mask input (SetMaskTypeToBinary), read where each sample's value comes
 * from. Other settings (README.md lists them) render without the peel,
 * with a warning.
 *
 * @sa
 * vtkPeel vtkPeelStack vtkPeelDeformFilter vtkPeelFeatureField vtkPeelFeaturePlacement
 * vtkOpenGLGPUVolumeRayCastMapper
 */

#ifndef vtkPeelVolumeMapper_h
#define vtkPeelVolumeMapper_h

#include "PeelAwayRenderingModule.h" // For export macro
#include "vtkNew.h"                  // For vtkNew
#include "vtkOpenGLGPUVolumeRayCastMapper.h"
#include "vtkPeelFeatureField.h" // For vtkNew<vtkPeelFeatureField>, AlignmentModes
#include "vtkPeelStack.h"        // For the inline conveniences
#include "vtkWeakPointer.h"      // For LastMask

#include <string> // For std::string
#include <vector> // For std::vector

class vtkColorTransferFunction;
class vtkImageData;
class vtkPeel;
class vtkPeelContexts;
class vtkPeelDirectionFold;
class vtkPeelHookCheck;
class vtkPeelProxyGeometry;
class vtkPeelShaderInjector;
class vtkPeelStack;
class vtkPeelSteadyLights;
class vtkPeelTextures;
class vtkMatrix4x4;
class vtkOpenGLRenderWindow;
class vtkPiecewiseFunction;
class vtkProp3D;

class PEELAWAYRENDERING_EXPORT vtkPeelVolumeMapper : public vtkOpenGLGPUVolumeRayCastMapper
{
public:
  static vtkPeelVolumeMapper* New();
  vtkTypeMacro(vtkPeelVolumeMapper, vtkOpenGLGPUVolumeRayCastMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The peels to render, in order (vtkPeelStack): each applies to the volume
   * as the peels added before it left it, so where boxes overlap a later
   * peel samples through the earlier ones and can open the floor (or the
   * flap) of an earlier one. The mapper has a stack of its own; SetPeels
   * shares another one (with a vtkPeelDeformFilter, a vtkPeelRepresentation;
   * null gives the mapper a new empty stack), and GetPeels is never null.
   * The shader is built for the number of peels in use: a change of the
   * stack's membership (vtkPeelStack::MembershipChangedEvent) or of the
   * stack rebuilds it once; placing, turning or animating the peels never
   * does. A sample inside no template box, or inside one, takes one
   * evaluation (one template and one volume fetch), as with one peel, plus
   * a box test per peel.
   */
  void SetPeels(vtkPeelStack* peels);
  vtkPeelStack* GetPeels() { return this->Peels; }
  ///@}

  ///@{
  /**
   * Conveniences that edit GetPeels() (see vtkPeelStack): SetPeel makes a
   * peel the only one (null: none, the stock ray caster; the default);
   * GetPeel() is the first. AddPeel refuses a null peel, one already
   * rendered and more than vtkPeelStack::GetMaximumNumberOfPeels(), with an
   * error.
   */
  void SetPeel(vtkPeel* peel) { this->Peels->SetPeel(peel); }
  vtkPeel* GetPeel() { return this->GetPeel(0); }
  vtkPeel* GetPeel(int i) { return this->Peels->GetPeel(i); }
  bool AddPeel(vtkPeel* peel) { return this->Peels->AddPeel(peel); }
  void RemovePeel(vtkPeel* peel) { this->Peels->RemovePeel(peel); }
  void RemoveAllPeels() { this->Peels->RemoveAllPeels(); }
  int GetNumberOfPeels() { return this->Peels->GetNumberOfPeels(); }
  ///@}

  ///@{
  /**
   * Switch the peel on and off without removing it. Default on.
   */
  vtkSetMacro(PeelEnabled, bool);
  vtkGetMacro(PeelEnabled, bool);
  vtkBooleanMacro(PeelEnabled, bool);
  ///@}

  ///@{
  /**
   * Optional colour and scalar opacity for material shown through the
   * template (the flap), as in the thesis's Fig. 5.2. When only one is set,
   * the volume property's other function is used with it. Default none: the
   * flap uses the volume property's functions and the shader has no extra
   * lookup.
   */
  virtual void SetPeeledColor(vtkColorTransferFunction* color);
  vtkGetObjectMacro(PeeledColor, vtkColorTransferFunction);
  virtual void SetPeeledScalarOpacity(vtkPiecewiseFunction* opacity);
  vtkGetObjectMacro(PeeledScalarOpacity, vtkPiecewiseFunction);
  ///@}

  enum SamplingModes
  {
    Template = 0,
    Analytic = 1
  };

  ///@{
  /**
   * How the peel is sampled. Template (the default, the general path) reads
   * displacement and region from the peel's template texture; Analytic
   * evaluates the rigid peel's exact inverse in the shader, with no texture
   * (exact region boundaries, and the reference for the template's error).
   * Changing the mode rebuilds the shader once. A curling peel
   * (vtkPeel::SetTemplateTypeToCurl) has no analytic form: with one, the
   * render is in Template mode, with a warning.
   */
  vtkSetClampMacro(SamplingMode, int, Template, Analytic);
  vtkGetMacro(SamplingMode, int);
  void SetSamplingModeToTemplate() { this->SetSamplingMode(Template); }
  void SetSamplingModeToAnalytic() { this->SetSamplingMode(Analytic); }
  const char* GetSamplingModeAsString();
  ///@}

  ///@{
  /**
   * Template mode only: decide the regions from the interpolated source
   * position (u, u + D) instead of the nearest grid point, so that cut
   * surfaces fall between template texels and show no staircase. For a
   * rigid peel the interpolated displacement is exact, so the image is the
   * analytic mode's at any template resolution, for no more than the binary
   * mask costs (docs/ACCURACY.md, docs/PERFORMANCE.md). Default on; off gives the thesis's binary
   * mask, for comparison. Changing it rebuilds the shader once.
   */
  vtkSetMacro(SmoothRegions, bool);
  vtkGetMacro(SmoothRegions, bool);
  vtkBooleanMacro(SmoothRegions, bool);
  ///@}

  ///@{
  /**
   * How the peel meets the feature of interest
   * (vtkPeelFeatureField::AlignmentModes). Axis (the default): the
   * template's regions alone decide. Feature: the peel is aligned with the
   * feature mask's feature (thesis Eq. 3.5, docs/DESIGN.md §3.3.5): samples inside
   * the feature are never displaced, and displaced samples whose source lies
   * in it are empty, so the cut follows the feature's surface (between
   * voxels: see vtkPeelFeatureField). Needs a usable feature mask; without
   * one the peel renders axis-aligned, with an error that names the
   * problem. Changing it rebuilds the shader once.
   */
  vtkSetClampMacro(Alignment, int, vtkPeelFeatureField::Axis, vtkPeelFeatureField::Feature);
  vtkGetMacro(Alignment, int);
  void SetAlignmentToAxis() { this->SetAlignment(vtkPeelFeatureField::Axis); }
  void SetAlignmentToFeature() { this->SetAlignment(vtkPeelFeatureField::Feature); }
  const char* GetAlignmentAsString()
  {
    return vtkPeelFeatureField::GetAlignmentAsString(this->Alignment);
  }
  ///@}

  ///@{
  /**
   * The feature of interest for Feature alignment: a label image on the
   * input's grid (single-component integer scalars; same dimensions,
   * origin, spacing and direction) and the feature's label (default 1).
   * The mask is never modified. Without Feature alignment it is not used,
   * and the shader holds no mask fetch. Setting either leaves the mapper
   * unmodified (a modified mapper rebuilds its shader): the field's own
   * time brings the texture upload.
   */
  void SetFeatureMask(vtkImageData* mask) { this->FeatureField->SetMask(mask); }
  vtkImageData* GetFeatureMask() { return this->FeatureField->GetMask(); }
  void SetFeatureLabel(int label) { this->FeatureField->SetLabel(label); }
  int GetFeatureLabel() { return this->FeatureField->GetLabel(); }
  ///@}

  /// The feature field the mapper aligns the peel with (its mask and label
  /// are the ones set above): vtkPeelPicker picks with the same rules.
  vtkPeelFeatureField* GetFeatureField() { return this->FeatureField; }

  ///@{
  /**
   * What empty space (the cut, and everything outside the volume) reads as
   * for gradients; it is always fully transparent. NaN (the default) means
   * the minimum of the input's scalar range.
   */
  vtkSetMacro(EmptyValue, double);
  vtkGetMacro(EmptyValue, double);
  ///@}

  /**
   * Bounds of the input grown by a view-independent bound of the peel's
   * template box, so that the renderer's clipping range holds the flap.
   */
  double* GetBounds() override;
  using vtkOpenGLGPUVolumeRayCastMapper::GetBounds;

  /**
   * Whether SetPartitions split the volume into more than one block: a
   * partitioned volume renders without the peel (and vtkPeelPicker picks it
   * without the peel). Default false.
   */
  vtkGetMacro(Partitioned, bool);

  /**
   * How many renders rebuilt the ray-casting shader (for tests and
   * benchmarks: animating a peel must not rebuild it).
   */
  vtkGetMacro(NumberOfShaderBuilds, vtkIdType);

  /// How many times a peel template was uploaded to the GPU.
  vtkIdType GetNumberOfTemplateUploads();

  /**
   * Orients a peel for the renderer's active camera and the prop's matrix,
   * as every render does: a convenience for
   * vtkPeelCameraOrientation::OrientPeel, which says how.
   */
  static bool OrientPeel(vtkPeel* peel, vtkRenderer* ren, vtkProp3D* prop);

  /**
   * As the superclass's (not virtual there). Partitioned volumes render
   * without the peel, with a warning.
   */
  void SetPartitions(unsigned short x, unsigned short y, unsigned short z);

  /**
   * As the superclass's, but what VTK's ray caster cannot draw at all (no
   * input, no usable scalars, a scalar count that does not match the image,
   * cell scalars on a 2D image, a 2D image seen exactly along its
   * flat axis by a parallel camera) is an error said once, until it
   * changes, and nothing is drawn; VTK would say it on every frame.
   */
  void Render(vtkRenderer* ren, vtkVolume* vol) override;
  /// As the superclass's, but without an input an error said once, not the
  /// executive's on every call.
  using vtkOpenGLGPUVolumeRayCastMapper::Update;
  void Update(int port) override;
  void GPURender(vtkRenderer* ren, vtkVolume* vol) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkPeelVolumeMapper();
  ~vtkPeelVolumeMapper() override;

  /// Whether this render can use the peel; warns (once per reason) if not.
  bool CanPeel(vtkVolume* vol);

  /// Prepares textures and uniforms for one render; false: render stock.
  /// The steps below, in order.
  bool PreparePeel(vtkRenderer* ren, vtkVolume* vol);

  struct RenderState;
  /// The volume's texture and the frames between texture and data space.
  bool PrepareFrames(vtkRenderer* ren, vtkVolume* vol, RenderState& state);
  /// Orients the peels for the view and keeps those with a usable matrix
  /// (ActivePeels); says why the others were left out, once.
  bool CollectPeels(vtkRenderer* ren, vtkVolume* vol, RenderState& state);
  /// The shader's configuration, with the textures it reads.
  bool Configure(vtkOpenGLRenderWindow* window, vtkVolume* vol, RenderState& state);
  /// Every uniform of the configuration, for this render.
  void UploadUniforms(vtkVolume* vol, RenderState& state);

  /// Whether this render aligns the peel with a usable feature; says why
  /// not (once per problem) if Feature alignment was asked for.
  bool UseFeature(vtkOpenGLRenderWindow* window);

  vtkPeelStack* Peels;
  unsigned long PeelsObserver = 0;
  bool PeelEnabled;
  vtkColorTransferFunction* PeeledColor;
  vtkPiecewiseFunction* PeeledScalarOpacity;
  double EmptyValue;
  int SamplingMode;
  bool SmoothRegions;
  int Alignment;
  vtkIdType NumberOfShaderBuilds;

private:
  vtkPeelVolumeMapper(const vtkPeelVolumeMapper&) = delete;
  void operator=(const vtkPeelVolumeMapper&) = delete;

  // Per window and per volume (see vtkPeelContexts); Injector and Textures
  // are the current render's.
  vtkPeelContexts* Contexts = nullptr;
  vtkPeelShaderInjector* Injector = nullptr;
  vtkPeelSteadyLights* SteadyLights = nullptr;
  vtkPeelHookCheck* HookCheck = nullptr;
  // Composes the shader as the ray caster does (its template and
  // substitutions are protected).
  friend class vtkPeelHookCheck;
  vtkPeelTextures* Textures = nullptr;
  // Set while rendering and while the ray caster releases its resources
  // (see ReleaseGraphicsResources).
  bool InRender = false;
  bool InRelease = false;
  vtkNew<vtkPeelFeatureField> FeatureField;
  std::string FeatureProblem;
  double PeelBounds[6];
  vtkPeelProxyGeometry* ProxyGeometry;
  // Draws an image with a direction matrix as the volume matrix places the
  // axis-aligned image.
  vtkPeelDirectionFold* DirectionFold;
  bool ShaderUpdated;
  bool Partitioned;
  unsigned long ShaderObserver;
  std::string LastWarning;
  // What the ray caster cannot draw (vtkPeelInputCheck::DrawProblem), said
  // once; whether there is one.
  std::string DrawProblem;
  // The mask input and type of the last frame (see Render).
  vtkWeakPointer<vtkImageData> LastMask;
  int LastMaskType = -1;
  bool SayDrawProblem(const std::string& problem);
  // The peels of this render (those with a usable matrix), and why the
  // others were left out.
  std::vector<vtkPeel*> ActivePeels;
  std::string PeelProblem;
  bool AnalyticCurlWarned = false;
};

#endif
