/**
 * @class   vtkBCCRayCastMapper
 * @brief   reference CPU ray caster for BCC (and Cartesian) volumes
 *
 * The ray caster of thesis section 7.3 (Mattausch 2003): the ground truth of
 * the suite's other mappers and the test bed of its reconstruction schemes.
 * One ray per pixel samples the field every SampleDistance inside the sample
 * bounds; each sample is reconstructed, classified (post-classification),
 * shaded and composited front to back with early ray termination. The field
 * is the scalars through Scheme (vtkBCCInterpolatorFactory numbering, as on
 * every BCC mapper), an interpolator of the caller's (SetInterpolator()) or
 * an analytic field (SetAnalyticField(), exact value and gradient).
 * Classification uses component 0 of the vtkVolumeProperty: colour and scalar
 * opacity (vtkBCCTransferFunctionTable on their node ranges) times the
 * gradient opacity, or in TF_2D mode its TransferFunction2D; opacity is
 * corrected from ScalarOpacityUnitDistance to the sample distance (Max,
 * "Optical models for direct volume rendering", IEEE TVCG 1(2), 1995).
 * Shading: two-sided Phong over the lights vtkBCCVolumeMapperHelper collects,
 * gradients as GradientSource says. Pixel (i, j) is the ray through NDC
 * (2 (i + 0.5) / width - 1, 2 (j + 0.5) / height - 1), orthographic or
 * perspective, so images line up with the other mappers. NaN samples are
 * transparent. Render() draws through vtkRayCastImageDisplayHelper;
 * RenderToImage() needs no window. Threaded with vtkBCCSMPTools.
 *
 * @sa vtkBCCInterpolatorFactory vtkBCCTransferFunctionTable vtkBCCGPURayCastMapper
 */
#ifndef vtkBCCRayCastMapper_h
#define vtkBCCRayCastMapper_h

#include "vtkBCCGradientFilter.h"   // For the GradientMethod range
#include "vtkBCCRenderingModule.h" // For export macro
#include "vtkVolumeMapper.h"

#include <string> // For GradientArrayName

class vtkBCCAnalyticField;
class vtkBCCInterpolator;
class vtkCamera;
class vtkDataArray;
class vtkImageData;
class vtkMatrix4x4;
class vtkRayCastImageDisplayHelper;
class vtkVolumeProperty;

class VTKBCCRENDERING_EXPORT vtkBCCRayCastMapper : public vtkVolumeMapper
{
public:
  static vtkBCCRayCastMapper* New();
  vtkTypeMacro(vtkBCCRayCastMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum GradientSources
  {
    GRADIENT_FROM_INTERPOLATOR = 0,
    GRADIENT_FROM_ARRAY = 1,
    GRADIENT_FROM_ESTIMATE = 2,
    GRADIENT_AUTOMATIC = 3
  };

  ///@{
  /**
   * The reconstruction scheme (vtkBCCInterpolatorFactory::Scheme, the
   * numbering of vtkBCCGPURayCastMapper and vtkBCCTextureSlicingMapper;
   * default BARYCENTRIC), created through the factory on first use. On a
   * Cartesian input the BCC schemes draw as CC_TRILINEAR (as the GPU ray
   * caster draws Cartesian data); a Cartesian scheme on a BCC input is
   * refused with the interpolator's error. SetScheme refuses numbers outside
   * the enum and SetSchemeByName unknown names (the factory's names and
   * aliases), each with an error, keeping the scheme. GetSchemeName is the
   * factory's name of Scheme.
   */
  void SetScheme(int scheme);
  vtkGetMacro(Scheme, int);
  bool SetSchemeByName(const char* name);
  const char* GetSchemeName();
  ///@}

  ///@{
  /**
   * An interpolator of the caller's own (default nullptr): when set, it
   * reconstructs the field instead of Scheme (its own settings, e.g. a
   * prefilter or out-of-domain policy, are kept); set nullptr to return to
   * Scheme.
   */
  void SetInterpolator(vtkBCCInterpolator* interpolator);
  vtkGetObjectMacro(Interpolator, vtkBCCInterpolator);
  ///@}

  ///@{
  /**
   * Render an analytic field instead of the input's samples (the ground
   * truth; default nullptr). The input still bounds the rays.
   */
  void SetAnalyticField(vtkBCCAnalyticField* field);
  vtkGetObjectMacro(AnalyticField, vtkBCCAnalyticField);
  ///@}

  ///@{
  /**
   * Distance between samples along a ray, in data coordinates. Zero or
   * negative (default 0) means automatic: half the lattice constant T
   * (T = min(sx, sy, 2 sz) on BCC, the smallest spacing on Cartesian).
   */
  vtkSetMacro(SampleDistance, double);
  vtkGetMacro(SampleDistance, double);
  ///@}

  /**
   * The sample distance the next frame uses for the current input (the
   * automatic one when SampleDistance <= 0); 0 without a usable input.
   */
  double GetEffectiveSampleDistance();

  ///@{
  /**
   * A ray stops once its accumulated opacity reaches this value (default
   * 0.99; 1 disables early ray termination).
   */
  vtkSetClampMacro(EarlyRayTerminationThreshold, double, 0.0, 1.0);
  vtkGetMacro(EarlyRayTerminationThreshold, double);
  ///@}

  ///@{
  /**
   * Where gradients come from (shading, gradient opacity, 2D transfer
   * functions; only at samples of non-zero scalar opacity):
   * GRADIENT_FROM_INTERPOLATOR, the exact derivative of the reconstruction;
   * GRADIENT_FROM_ARRAY, the 3-component point array GradientArrayName
   * (e.g. vtkBCCGradientFilter's "Gradient"); GRADIENT_FROM_ESTIMATE,
   * gradients estimated once per input at the samples with GradientMethod;
   * GRADIENT_AUTOMATIC (default), the array when the input has it, else the
   * derivative when it is continuous
   * (vtkBCCVolumeMapperHelper::HasContinuousGradient), else the estimate
   * (the derivative of a C0 scheme is constant per cell and draws the cells
   * on flat surfaces). Arrays and estimates are reconstructed with the
   * field's scheme per component; an analytic field uses its own gradient.
   */
  vtkSetClampMacro(GradientSource, int, GRADIENT_FROM_INTERPOLATOR, GRADIENT_AUTOMATIC);
  vtkGetMacro(GradientSource, int);
  void SetGradientSourceToInterpolator() { this->SetGradientSource(GRADIENT_FROM_INTERPOLATOR); }
  void SetGradientSourceToArray() { this->SetGradientSource(GRADIENT_FROM_ARRAY); }
  void SetGradientSourceToEstimate() { this->SetGradientSource(GRADIENT_FROM_ESTIMATE); }
  void SetGradientSourceToAutomatic() { this->SetGradientSource(GRADIENT_AUTOMATIC); }
  ///@}

  ///@{
  /**
   * The estimator of GRADIENT_FROM_ESTIMATE on BCC volumes
   * (vtkBCCGradientFilter::Methods; default CENTRAL_DIFFERENCES_3); Cartesian
   * volumes always use central differences.
   */
  vtkSetClampMacro(GradientMethod, int, vtkBCCGradientFilter::CENTRAL_DIFFERENCES_1,
    vtkBCCGradientFilter::RECONSTRUCTION);
  vtkGetMacro(GradientMethod, int);
  ///@}

  ///@{
  /**
   * Name of the 3-component point array GRADIENT_FROM_ARRAY and
   * GRADIENT_AUTOMATIC read (default "Gradient").
   */
  void SetGradientArrayName(const char* name);
  const char* GetGradientArrayName() { return this->GradientArrayName.c_str(); }
  ///@}

  /**
   * Render the input through `camera` into a width x height image without a
   * window: point data "RGBA", 4 float components in [0, 1], premultiplied
   * by alpha (so RGB is the image over black), pixel (i, j) with j upwards.
   * The aspect ratio is width / height; lighting is a white headlight.
   * Returns nullptr (after an error) when something is missing or invalid.
   */
  VTK_NEWINSTANCE vtkImageData* RenderToImage(
    vtkCamera* camera, int width, int height, vtkVolumeProperty* property);

  /**
   * Ray cast the volume for the renderer's camera and lights and draw it.
   */
  void Render(vtkRenderer* renderer, vtkVolume* volume) override;

  ///@{
  /**
   * The bounds of the input's samples (on BCC the odd planes' half shift
   * included).
   */
  double* GetBounds() VTK_SIZEHINT(6) override;
  void GetBounds(double bounds[6]) override;
  ///@}

  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkBCCRayCastMapper();
  ~vtkBCCRayCastMapper() override;

  int Scheme;
  vtkBCCInterpolator* Interpolator;
  vtkBCCAnalyticField* AnalyticField;
  double SampleDistance;
  double EarlyRayTerminationThreshold;
  int GradientSource;
  int GradientMethod;
  std::string GradientArrayName;

private:
  vtkBCCRayCastMapper(const vtkBCCRayCastMapper&) = delete;
  void operator=(const vtkBCCRayCastMapper&) = delete;

  bool CastRays(vtkImageData* image, vtkDataArray* scalars, vtkVolumeProperty* property,
    vtkMatrix4x4* dataToNDC, const double viewDirection[3], int width, int height,
    bool texelCentresSpanViewport, float* rgba);
  vtkBCCInterpolator* PrepareInterpolator(
    vtkImageData* image, const double viewDirection[3], bool needsGradient);

  struct Internals;
  Internals* Internal;
  vtkRayCastImageDisplayHelper* DisplayHelper;
};

#endif
