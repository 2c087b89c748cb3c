/**
 * @class   vtkPeelTextures
 * @brief   the GPU textures of a peel: template, peel transfer function, feature
 *
 * vtkPeelTextures owns the 3D texture that holds a peel template (RGBA32F:
 * displacement and region, linear filtering for D; the shader reads the
 * region with texelFetch, so it is never blended) and the 2D table of the
 * separate transfer function for peeled material (colour and unit-distance
 * opacity over the volume's scalar range), and the feature of interest's
 * signed distance field (R8, linear filtering: vtkPeelFeatureField's
 * encoding). Each is uploaded only when its
 * source changed, so animating the angle costs one template upload per
 * frame and nothing else.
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
#include "vtkSmartPointer.h" // For vtkSmartPointer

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
   * Uploads the template (4-component float point data) if it changed since
   * the last upload. Returns false, with an error, if it cannot be used,
   * also when it exceeds the GL's 3D texture size or 1 GiB (a 512^3
   * template is 2 GiB).
   */
  bool UpdateTemplate(vtkOpenGLRenderWindow* window, vtkImageData* peelTemplate);

  /**
   * Uploads the peel transfer function table over the given scalar range if
   * the functions or the range changed. A missing function takes the
   * volume's (color or opacity) in its place.
   */
  bool UpdateTransferFunction(vtkOpenGLRenderWindow* window, vtkColorTransferFunction* color,
    vtkPiecewiseFunction* opacity, const double range[2]);

  /**
   * Uploads a vtkPeelFeatureField's field (unsigned char point scalars) if
   * it changed. Returns false, with an error, if it cannot be used.
   */
  bool UpdateFeature(vtkOpenGLRenderWindow* window, vtkImageData* field);

  vtkTextureObject* GetTemplateTexture() { return this->Template; }
  vtkTextureObject* GetFeatureTexture() { return this->Feature; }
  vtkTextureObject* GetTransferFunctionTexture() { return this->TransferFunction; }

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
  vtkImageData* UploadedFeature = nullptr; // identity only, never dereferenced
  vtkMTimeType UploadedFeatureTime = 0;
  vtkImageData* UploadedTemplate = nullptr; // identity only, never dereferenced
  vtkMTimeType UploadedTemplateTime = 0;
  vtkImageData* RefusedTemplate = nullptr; // identity only, never dereferenced
  vtkMTimeType RefusedTemplateTime = 0;
  vtkWindow* FailedWindow = nullptr; // could not create float 3D textures; identity only
  vtkMTimeType UploadedTransferTime = 0;
  double UploadedRange[2] = { 0.0, 0.0 };
  vtkIdType NumberOfTemplateUploads = 0;
};

#endif
// VTK-HeaderTest-Exclude: vtkPeelTextures.h
