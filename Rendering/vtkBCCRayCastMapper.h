/**
 * @class   vtkBCCRayCastMapper
 * @brief   reference CPU ray caster for BCC (and Cartesian) volumes
 *
 * The ray caster of thesis section 7.3: the test bed that compares
 * reconstruction schemes and the ground truth for the suite's other mappers.
 * It casts one ray per pixel through the camera of a vtkRenderer (or a
 * vtkCamera given to RenderToImage()), samples the field every
 * SampleDistance along the ray inside the volume's sample bounds, classifies
 * every sample after reconstruction (post-classification), shades it and
 * composites front to back with early ray termination.
 *
 * - Field: a vtkBCCInterpolator (SetInterpolator(); any scheme that accepts the
 *   input, BCC or Cartesian) or a vtkBCCAnalyticField (SetAnalyticField(), the
 *   ground truth: value and gradient straight from the field, the input only
 *   bounds the rays). With neither set, the mapper creates the barycentric
 *   scheme through vtkBCCInterpolatorFactory for BCC inputs, and Cartesian
 *   trilinear for Cartesian ones. View-dependent schemes get the view
 *   direction of every frame. The interpolator reconstructs the mapper's
 *   point scalars (ScalarMode, SelectScalarArray(); default: the active
 *   ones), which it requires unless an analytic field is set.
 * - Gradient (for shading, gradient opacity and 2D transfer functions):
 *   GRADIENT_FROM_INTERPOLATOR (default: the exact derivative of the
 *   reconstruction) or GRADIENT_FROM_ARRAY (a precomputed 3-component point
 *   array named GradientArrayName, e.g. vtkBCCGradientFilter's "Gradient",
 *   reconstructed with the same scheme per component). The analytic field
 *   always uses its exact gradient.
 * - Classification (vtkVolumeProperty, component 0): the scalar colour and
 *   opacity transfer functions; times the gradient opacity function of the
 *   gradient magnitude when it is set and not disabled; or, when the
 *   property's TransferFunctionMode is TF_2D and it has a TransferFunction2D,
 *   that table: a 4-component image whose x coordinate (origin + i spacing)
 *   is the scalar value and whose y coordinate is the gradient magnitude
 *   (bilinear lookup, clamped to the table).
 * - Opacity correction: an opacity alpha defined for the property's
 *   ScalarOpacityUnitDistance d_ref becomes 1 - (1 - alpha)^(d / d_ref) for
 *   the sample distance d (Max, "Optical models for direct volume
 *   rendering", IEEE TVCG 1(2), 1995: the transparency of a homogeneous
 *   segment is exponential in its length).
 * - Shading (when the property's Shade is on): Phong with the property's
 *   Ambient, Diffuse, Specular and SpecularPower, summed over the renderer's
 *   switched-on lights (directional lights, and positional ones as point
 *   lights without attenuation or cone, as vtkBCCVolumeMapperHelper collects
 *   them; a white headlight if none is on), two-sided (the normal is the
 *   gradient direction turned towards the viewer). RenderToImage() uses a
 *   white headlight. A sample whose
 *   gradient vanishes gets ambient plus diffuse light, as if lit head-on.
 * - Cameras: orthographic and perspective; pixel (i, j) is the ray through
 *   the normalized device coordinates (2 (i + 0.5) / width - 1,
 *   2 (j + 0.5) / height - 1) of the camera's composite projection matrix,
 *   so images line up with other mappers. Samples lie at multiples of
 *   SampleDistance from the near plane along each ray.
 * - Volume matrix: rays are cast in the data coordinates of the vtkVolume
 *   (SampleDistance is measured there; light and view directions are
 *   carried there by the inverse matrix, exact for rigid transforms).
 *
 * Render() computes the image on the CPU with vtkBCCSMPTools (ray batches; the
 * reconstruction of each batch runs through the interpolator's parallel
 * EvaluateBatch) and draws it through vtkRayCastImageDisplayHelper as a
 * premultiplied texture at the depth of the volume's centre. The texture is
 * drawn with linear filtering whose texel centres span the viewport from
 * the first to the last pixel centre, so the on-screen rays are cast through
 * those texel centres. RenderToImage() needs no window.
 *
 * Samples whose value is NaN (e.g. under the interpolator's NaN
 * out-of-domain policy) are skipped (transparent); the image never holds
 * NaN or Inf.
 */
#ifndef vtkBCCRayCastMapper_h
#define vtkBCCRayCastMapper_h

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
    GRADIENT_FROM_ARRAY = 1
  };

  ///@{
  /**
   * The reconstruction scheme (default nullptr: barycentric for BCC inputs,
   * Cartesian trilinear for Cartesian inputs, created on first use).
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
   * Where gradients come from (default GRADIENT_FROM_INTERPOLATOR).
   */
  vtkSetClampMacro(GradientSource, int, GRADIENT_FROM_INTERPOLATOR, GRADIENT_FROM_ARRAY);
  vtkGetMacro(GradientSource, int);
  void SetGradientSourceToInterpolator() { this->SetGradientSource(GRADIENT_FROM_INTERPOLATOR); }
  void SetGradientSourceToArray() { this->SetGradientSource(GRADIENT_FROM_ARRAY); }
  ///@}

  ///@{
  /**
   * Name of the 3-component point array GRADIENT_FROM_ARRAY reads (default
   * "Gradient").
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

  vtkBCCInterpolator* Interpolator;
  vtkBCCAnalyticField* AnalyticField;
  double SampleDistance;
  double EarlyRayTerminationThreshold;
  int GradientSource;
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
