/**
 * @class   vtkPeelShaderInjector
 * @brief   installs and removes the peel's shader replacements on a volume
 *
 * vtkPeelShaderInjector owns the set of fragment-shader replacements and
 * custom uniforms that turn VTK's GPU ray caster into a template-aware one
 * (the GLSL is in Rendering/glsl). It installs them on a volume's
 * vtkShaderProperty once per configuration and removes exactly the keys it
 * added, so that a user's own replacements and uniforms on the same volume
 * keep working. Installing the same configuration twice changes nothing (and
 * so never rebuilds the shader).
 *
 * This is a private helper of vtkPeelVolumeMapper.
 *
 * @sa
 * vtkPeelVolumeMapper vtkShaderProperty
 */

#ifndef vtkPeelShaderInjector_h
#define vtkPeelShaderInjector_h

#include "vtkObject.h"
#include "vtkWeakPointer.h" // For vtkWeakPointer

#include <string>
#include <vector>

class vtkShaderProperty;
class vtkUniforms;

class vtkPeelShaderInjector : public vtkObject
{
public:
  static vtkPeelShaderInjector* New();
  vtkTypeMacro(vtkPeelShaderInjector, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The features a peel shader is specialised for.
  struct Configuration
  {
    bool SeparateTransferFunction = false;
    bool Shade = false;
    /// Whether the volume property's gradient opacity applies (the gradient's
    /// magnitude is then needed, and the gradient also without shading).
    bool GradientOpacity = false;
    bool Analytic = false;
    bool SmoothRegions = false;
    bool Feature = false;
    /// How many peels are applied (the shader's per-peel arrays and loops).
    int PeelCount = 1;
    /// Whether one of them curls (vtkPeel::IsRigid false).
    bool Curl = false;
    /// The ray caster's blend mode (vtkVolumeMapper::BlendModes): composite,
    /// isosurface, slice, or a reduction (maximum, minimum, average,
    /// additive).
    int BlendMode = 0;
    /// Whether the mapper's binary mask input applies: the shader reads it
    /// where each sample's value comes from.
    bool BinaryMask = false;
    /// Whether the volume property's transfer function is 2D (scalar x
    /// gradient magnitude): the opacity of a sample then waits for its
    /// gradient, and region 3 reads the table's visibility.
    bool TransferFunction2D = false;
    /// The scalars' components (1 to 4), read together at each sample's
    /// source, and whether they are independent (each with its own
    /// transfer function, weight and gradient) or dependent (RGBA, LA).
    int Components = 1;
    bool IndependentComponents = true;
    bool operator==(const Configuration& o) const
    {
      return this->SeparateTransferFunction == o.SeparateTransferFunction &&
        this->Shade == o.Shade && this->GradientOpacity == o.GradientOpacity &&
        this->Analytic == o.Analytic && this->SmoothRegions == o.SmoothRegions &&
        this->Feature == o.Feature && this->PeelCount == o.PeelCount && this->Curl == o.Curl &&
        this->BlendMode == o.BlendMode && this->BinaryMask == o.BinaryMask &&
        this->TransferFunction2D == o.TransferFunction2D && this->Components == o.Components &&
        this->IndependentComponents == o.IndependentComponents;
    }
  };

  /**
   * The peel shader's custom uniforms, one row each in the uniform table
   * (GetUniformTable): the table decides which configurations declare a
   * uniform, its GLSL type, whether it holds one value per peel and its
   * neutral value, and SetUniform uploads by the same row. Samplers are
   * declared as int (their texture unit: custom uniforms can only be
   * scalars, vectors and matrices) and retyped by a replacement.
   */
  enum Uniform : int
  {
    TexToTemplate,
    TemplateToTex,
    EmptyRaw,
    GradientReach,
    InverseRotation,
    GradientTransform,
    RayBoxMin,
    RayBoxMax,
    Template,
    TemplatePoints,
    TemplateOrigin,
    ThesisRegions,
    TransferFunction,
    OpacityUnitDistance,
    Rigid,
    Feature,
    TexToFeature,
    FeatureReach,
    Visibility,
    NumberOfUniforms
  };

  enum class UniformType
  {
    Float,
    Vec2,
    Vec3,
    Vec4,
    Mat4,
    Sampler2D,
    Sampler3D
  };

  /// One row of the uniform table.
  struct UniformSpec
  {
    Uniform Id;
    const char* Name;
    UniformType Type;
    /// One value per peel (an array of PeelCount values) or one in all.
    bool PerPeel;
    /// The value installed with the declaration, before the first upload
    /// (matrices: the identity).
    float Neutral;
    /// Whether a configuration uses the uniform.
    bool (*UsedBy)(const Configuration&);
  };

  /// The uniform table: NumberOfUniforms rows, in Uniform order.
  static const UniformSpec* GetUniformTable();

  /// The floats one value of a type holds (samplers: 1, the unit).
  static int GetComponentCount(UniformType type);

  /**
   * Installs the replacements for a configuration on a shader property,
   * replacing those installed before (on this or another property). Does
   * nothing when the same configuration is already installed there.
   */
  void Install(vtkShaderProperty* property, const Configuration& configuration);

  /// Removes everything this injector installed; the shader is then stock.
  void Remove();

  /// Whether replacements are installed at the moment.
  bool IsInstalled() const { return this->Installed; }

  /// Whether the installed shader declares a uniform (its row's UsedBy).
  bool Uses(Uniform id) const;

  /**
   * Uploads a uniform of the installed configuration: values holds
   * GetComponentCount floats per value, one value or (per-peel uniforms)
   * PeelCount values; matrices as PackMatrix stores them. A uniform the
   * installed configuration does not use is refused with an error (a
   * mapper bug), as is a sampler given floats or a value given a unit.
   */
  void SetUniform(Uniform id, const float* values);
  void SetUniform(Uniform id, const std::vector<float>& values);
  void SetSamplerUnit(Uniform id, int unit);

  /// Stores a row-major 4x4 matrix as GLSL reads a custom matrix uniform
  /// (uploaded row by row with transpose off, GLSL sees the transpose).
  static void PackMatrix(const double m[4][4], float values[16]);

  /// Names of the custom uniforms a configuration uses, in table order.
  static std::vector<std::string> GetUniformNames(const Configuration& configuration);

  /**
   * Every text the injector adds to the shader for a configuration (the
   * replacement values and the retyped declarations), for tests that check
   * the GLSL against the uniform table.
   */
  static std::string GetInjectedText(const Configuration& configuration);

  /**
   * One shader replacement: the text it looks for (Original: in the ray
   * caster's raw template when First, else in the code the ray caster
   * generates from it), what it puts there, and whether it replaces every
   * occurrence (All). Required: whether the configuration's peel needs it
   * to take effect (without it the shader would be broken or half a peel);
   * OnlyWithClipping: needed only when the mapper has clipping planes (the
   * text is the ray caster's clipping code). Name says what it hooks into,
   * for messages.
   */
  struct Replacement
  {
    std::string Name;
    std::string Original;
    bool First;
    std::string Value;
    bool All;
    bool Required = true;
    bool OnlyWithClipping = false;
  };
  /// The replacements for a configuration, in the order they are installed.
  static std::vector<Replacement> MakeReplacements(const Configuration& configuration);
  /// Those installed now (empty when nothing is).
  const std::vector<Replacement>& GetInstalledReplacements() const
  {
    return this->InstalledReplacements;
  }

protected:
  vtkPeelShaderInjector();
  ~vtkPeelShaderInjector() override;

private:
  vtkPeelShaderInjector(const vtkPeelShaderInjector&) = delete;
  void operator=(const vtkPeelShaderInjector&) = delete;

  // The vtkUniforms setter a row's type and arity call for.
  static void Upload(
    vtkUniforms* uniforms, const UniformSpec& spec, int count, const float* values);

  vtkWeakPointer<vtkShaderProperty> Property;
  Configuration Current;
  bool Installed = false;
  std::vector<Replacement> InstalledReplacements;
  std::vector<std::string> InstalledUniforms;
};

#endif
// VTK-HeaderTest-Exclude: vtkPeelShaderInjector.h
