/**
 * @class   vtkPeelTextures
 * @brief   the GPU textures of a peel: template, peel transfer function, feature
 *
 * vtkPeelTextures owns the 3D texture that holds the peel templates
 * (RGBA32F: displacement and region, linear filtering for D; the shader
 * reads the region with texelFetch, so it is never blended; the templates of
 * several peels are stacked along z, each in its own block of texels) and
 * the 2D table of the
 * separate transfer function for peeled material (colour and unit-distance
 * opacity over the volume's scalar range), the visibility table of a 2D
 * transfer function (vtkPeelTransferFunction2D's rule, one texel per
 * column), and the feature of interest's
 * signed distance field (R8, linear filtering: vtkPeelFeatureField's
 * encoding). Each is uploaded only when its
 * source changed, so animating the angle of one peel costs the upload of its
 * template and nothing else.
 *
 * This is a private helper of vtkPeelVolumeMapper. It is created through
 * the object factory, so that a test can play an OpenGL that lacks float
 * 3D textures.
 *
 * @sa
 * vtkPeelVolumeMapper vtkTextureObject
 */

#ifndef vtkPeelTextures_h
#define vtkPeelTextures_h

#include "PeelAwayRenderingModule.h" // For export macro
#include "vtkObject.h"
#include "vtkPeelShaderInjector.h" // For Configuration
#include "vtkSmartPointer.h"       // For vtkSmartPointer

#include <map>    // For std::map
#include <vector> // For std::vector

class vtkColorTransferFunction;
class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkPiecewiseFunction;
class vtkTextureObject;
class vtkWindow;

class PEELAWAYRENDERING_EXPORT vtkPeelTextures : public vtkObject
{
public:
  static vtkPeelTextures* New();
  vtkTypeMacro(vtkPeelTextures, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Uploads the templates (4-component float point data, one per peel) that
   * changed since the last upload, stacked along z in one texture: only
   * the changed ones when the stack's layout is the same. Returns false,
   * with an error (said once per template until it changes), if one cannot
   * be used, also when the stack exceeds the GL's 3D texture size or 1 GiB
   * (a 512^3 template is 2 GiB).
   */
  bool UpdateTemplates(vtkOpenGLRenderWindow* window, const std::vector<vtkImageData*>& templates);

  /// One template: UpdateTemplates with one.
  bool UpdateTemplate(vtkOpenGLRenderWindow* window, vtkImageData* peelTemplate)
  {
    return this->UpdateTemplates(window, { peelTemplate });
  }

  /**
   * Where template i of the last UpdateTemplates lies in the texture: its
   * first texel and its points per axis.
   */
  void GetTemplatePlacement(int i, int origin[3], int points[3]);

  /**
   * Uploads the peel transfer function table over the given scalar range if
   * the functions or the range changed. A missing function takes the
   * volume's (color or opacity) in its place.
   */
  bool UpdateTransferFunction(vtkOpenGLRenderWindow* window, vtkColorTransferFunction* color,
    vtkPiecewiseFunction* opacity, const double range[2]);

  /**
   * Uploads the visibility table of a 2D transfer function (one R32F texel
   * per column of the table as the ray caster reads it:
   * vtkPeelTransferFunction2D::ComputeColumnMaxima) if the table changed, with linear or nearest
   * filtering as the ray caster reads the table. Returns false, with an
   * error, if the table cannot be used.
   */
  bool UpdateVisibility(vtkOpenGLRenderWindow* window, vtkImageData* table, bool linear);

  /**
   * Uploads a vtkPeelFeatureField's field (unsigned char point scalars) if
   * it changed. Returns false, with an error, if it cannot be used.
   */
  bool UpdateFeature(vtkOpenGLRenderWindow* window, vtkImageData* field);

  /**
   * Activates the textures the configuration reads and gives the shader
   * their units; they keep them until Deactivate, after the render.
   */
  void Activate(
    const vtkPeelShaderInjector::Configuration& configuration, vtkPeelShaderInjector* shader);
  /// Deactivates what Activate activated.
  void Deactivate();

  vtkTextureObject* GetTemplateTexture() { return this->Template; }
  vtkTextureObject* GetFeatureTexture() { return this->Feature; }
  vtkTextureObject* GetTransferFunctionTexture() { return this->TransferFunction; }
  vtkTextureObject* GetVisibilityTexture() { return this->Visibility; }

  /// How many times a template was uploaded (for tests and benchmarks).
  vtkGetMacro(NumberOfTemplateUploads, vtkIdType);

  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkPeelTextures();
  ~vtkPeelTextures() override;

  /// Creates the RGBA32F 3D texture of the template; false where this
  /// OpenGL cannot (a subclass can play such an OpenGL).
  virtual bool CreateTemplateTexture(vtkTextureObject* texture, const int dims[3], float* values);

private:
  vtkPeelTextures(const vtkPeelTextures&) = delete;
  void operator=(const vtkPeelTextures&) = delete;

  vtkSmartPointer<vtkTextureObject> Template;
  vtkSmartPointer<vtkTextureObject> TransferFunction;
  vtkSmartPointer<vtkTextureObject> Feature;
  vtkSmartPointer<vtkTextureObject> Visibility;
  vtkImageData* UploadedVisibility = nullptr; // identity only, never dereferenced
  vtkMTimeType UploadedVisibilityTime = 0;
  vtkImageData* UploadedFeature = nullptr; // identity only, never dereferenced
  vtkMTimeType UploadedFeatureTime = 0;
  // The templates in the texture, in order (identity only, never
  // dereferenced), their times and dimensions.
  std::vector<vtkImageData*> UploadedTemplates;
  std::vector<vtkMTimeType> UploadedTemplateTimes;
  std::vector<int> UploadedDimensions; // 3 per template
  // Templates refused, and their times: said once until they change.
  std::map<vtkImageData*, vtkMTimeType> RefusedTemplates;
  vtkWindow* FailedWindow = nullptr; // could not create float 3D textures; identity only
  vtkMTimeType UploadedTransferTime = 0;
  double UploadedRange[2] = { 0.0, 0.0 };
  vtkIdType NumberOfTemplateUploads = 0;
  std::vector<vtkTextureObject*> Active; // activated until Deactivate
};

#endif
// VTK-HeaderTest-Exclude: vtkPeelTextures.h
