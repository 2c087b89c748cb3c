/**
 * @class   vtkPeelHookCheck
 * @brief   checks that the peel's shader replacements take effect
 *
 * The peel hooks into VTK's ray caster by text replacements
 * (vtkPeelShaderInjector): some on the raw shader template, around its
 * //VTK:: tags or on text verbatim, and some on the code the ray caster
 * generates for the tags. A VTK whose shader text differs would leave a
 * replacement unapplied, and the shader broken or the peel half applied.
 * Run composes the shader as the ray caster's shader build does (the
 * shader property's "first" replacements on the template, then the ray
 * caster's own substitutions, then the others) and names every replacement
 * the peel needs that did not find its text. Message is the error the
 * mapper says then, once, before it draws the volume without the peel.
 * TakesEffect does both for a mapper's render, with the mapper's own
 * template and substitutions, again only when the configuration, the
 * shader property, the volume property or the mapper changed.
 *
 * This is a private helper of vtkPeelVolumeMapper.
 *
 * @sa
 * vtkPeelVolumeMapper vtkPeelShaderInjector vtkShaderProperty
 */

#ifndef vtkPeelHookCheck_h
#define vtkPeelHookCheck_h

#include "vtkPeelShaderInjector.h" // For vtkPeelShaderInjector::Replacement

#include <functional> // For std::function
#include <string>     // For std::string
#include <vector>     // For std::vector

#include "vtkTimeStamp.h"   // For vtkTimeStamp
#include "vtkWeakPointer.h" // For vtkWeakPointer

class vtkPeelVolumeMapper;
class vtkRenderer;
class vtkShaderProperty;
class vtkVolume;

class vtkPeelHookCheck
{
public:
  using Replacements = std::vector<vtkPeelShaderInjector::Replacement>;

  /**
   * Whether the configuration's hooks take effect on the shader the mapper
   * will build for the volume. The injector installs them on the volume's
   * shader property first (the check sees their uniforms declared) and, if
   * they do not, removes them again and Message is said as the mapper's
   * error (once, until the problem changes). The injector's own changes of
   * the property call for no new check.
   */
  bool TakesEffect(vtkPeelVolumeMapper* mapper, vtkPeelShaderInjector* injector, vtkRenderer* ren,
    vtkVolume* vol, const vtkPeelShaderInjector::Configuration& configuration);

  /**
   * Composes the fragment shader from rawTemplate with the property's
   * fragment replacements (the peel's hooks among them) and generate (the
   * ray caster's substitutions of its tags, given the text after the first
   * replacements), in the shader build's order (in each stage the
   * property's other replacements, then the hooks), and returns the names
   * of the hooks that are Required and found no text to replace (each
   * once; those OnlyWithClipping only when clipping). The property may hold
   * the hooks already, or not at all.
   */
  static std::vector<std::string> Run(const std::string& rawTemplate, vtkShaderProperty* property,
    const Replacements& hooks, const std::function<void(std::string&)>& generate,
    bool clipping = false);

  /// The error for missing hooks: what did not match, in which VTK, and
  /// that the volume is drawn without the peel.
  static std::string Message(const std::vector<std::string>& missing);

private:
  bool Checked = false;
  vtkPeelShaderInjector::Configuration Configuration;
  vtkWeakPointer<vtkShaderProperty> Property;
  vtkTimeStamp Time;
  std::string Problem;
};

#endif
// VTK-HeaderTest-Exclude: vtkPeelHookCheck.h
