/**
 * @class   vtkBCCGLSLReconstruction
 * @brief   the GPU mappers' one home for the GLSL reconstruction library
 *
 * What vtkBCCGPURayCastMapper and vtkBCCTextureSlicingMapper share about the
 * reconstruction schemes of Shaders/vtkBCCReconstruction*.glsl: which factory
 * schemes (vtkBCCInterpolatorFactory) have a GLSL form and their BCC_SCHEME
 * number, the library source for a scheme (its defines, the lattice sampling
 * and the scheme's family file), the scheme lookup by name with the error
 * reported as the mapper, and the quintic box spline's coefficients that the
 * mappers upload instead of the samples. Private to BCC::Rendering (not a
 * vtkObject, neither installed nor wrapped).
 */
#ifndef vtkBCCGLSLReconstruction_h
#define vtkBCCGLSLReconstruction_h

#include <string>

class vtkDataArray;
class vtkFloatArray;
class vtkImageData;
class vtkObject;

class vtkBCCGLSLReconstruction
{
public:
  /** BCC_SCHEME of a factory scheme (1 nearest ... 6 quintic box spline), 0 when it has none. */
  static int SchemeNumber(int scheme);

  /** True when a factory scheme has a GLSL form. */
  static bool IsSupported(int scheme) { return SchemeNumber(scheme) != 0; }

  /** The names of the schemes with a GLSL form, for messages ("nearest, ..."). */
  static const char* SupportedNames();

  /**
   * The library for the factory scheme `scheme`: the BCC_SCHEME and
   * BCC_HARDWARE_FILTERING defines, vtkBCCLatticeSampling.glsl and the
   * scheme's family file. Empty for a scheme without a GLSL form. The host
   * declares the uniforms (vtkBCCLatticeUniforms.glsl or VTK's custom uniforms).
   */
  static std::string Library(int scheme, bool hardwareFiltering);

  /** The factory number of `name`, or -1 with an error reported as `reporter`. */
  static int SchemeFromName(vtkObject* reporter, const char* name);

  /**
   * The interpolating quintic box spline coefficients of `scalars` (one
   * component, the samples of the BCC volume `image`) at the volume's own
   * sites, in point order, into `coefficients`; false when the prefilter fails.
   */
  static bool BoxSplineCoefficients(
    vtkImageData* image, vtkDataArray* scalars, vtkFloatArray* coefficients);
};

#endif
