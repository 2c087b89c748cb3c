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
    bool Analytic = false;
    bool SmoothRegions = false;
    bool Feature = false;
    /// How many peels are applied (the shader's per-peel arrays and loops).
    int PeelCount = 1;
    /// Whether one of them curls (vtkPeel::IsRigid false).
    bool Curl = false;
    bool operator==(const Configuration& o) const
    {
      return this->SeparateTransferFunction == o.SeparateTransferFunction &&
        this->Shade == o.Shade && this->Analytic == o.Analytic &&
        this->SmoothRegions == o.SmoothRegions && this->Feature == o.Feature &&
        this->PeelCount == o.PeelCount && this->Curl == o.Curl;
    }
  };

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

  /// Names of the custom uniforms a configuration uses (all of them are set
  /// by the mapper every frame). Those that hold one value per peel are
  /// arrays of PeelCount values.
  static std::vector<std::string> GetUniformNames(const Configuration& configuration);

protected:
  vtkPeelShaderInjector();
  ~vtkPeelShaderInjector() override;

private:
  vtkPeelShaderInjector(const vtkPeelShaderInjector&) = delete;
  void operator=(const vtkPeelShaderInjector&) = delete;

  struct Replacement
  {
    std::string Original;
    bool First;
    std::string Value;
    bool All;
  };
  static std::vector<Replacement> MakeReplacements(const Configuration& configuration);

  vtkWeakPointer<vtkShaderProperty> Property;
  Configuration Current;
  bool Installed = false;
  std::vector<Replacement> InstalledReplacements;
  std::vector<std::string> InstalledUniforms;
};

#endif
// VTK-HeaderTest-Exclude: vtkPeelShaderInjector.h
