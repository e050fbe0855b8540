/**
 * @class   vtkBCCGLSLReconstruction
 * @brief   the GPU mappers' one home for the GLSL reconstruction library
 *
 * What vtkBCCGPURayCastMapper and vtkBCCTextureSlicingMapper share about the
 * reconstruction schemes of Shaders/vtkBCCReconstruction*.glsl: which factory
 * schemes (vtkBCCInterpolatorFactory) have a GLSL form and their BCC_SCHEME
 * id and name, the library source for a scheme (its defines, the lattice sampling
 * and the scheme's family file), the scheme lookup by name with the error
 * reported as the mapper, and the prefiltered coefficients that the mappers
 * upload instead of the samples: the quintic box spline's (padded with the
 * prefilter's own boundary extension: in the samples' layout, as two
 * sub-lattice grids, or paired, a site and its partner in one texel as 12-bit
 * fixed point), and the two-lattice cubic B-spline's as two padded Cartesian grids,
 * one per sub-lattice, stacked along z in one texture
 * (Shaders/vtkBCCReconstructionTwoLattice.glsl; one texture because VTK's ray
 * caster binds one volume texture per input), and their z windows, four planes
 * per texel, for the ray caster's own four-channel texture. Private to
 * BCC::Rendering (not a vtkObject, neither installed nor wrapped).
 */
#ifndef vtkBCCGLSLReconstruction_h
#define vtkBCCGLSLReconstruction_h

#include <string>

class vtkDataArray;
class vtkFloatArray;
class vtkCommand;
class vtkImageData;
class vtkObject;

class vtkBCCGLSLReconstruction
{
public:
  /**
   * The GLSL scheme ids: the values of the BCC_SCHEME define that selects a
   * reconstruction in Shaders/vtkBCCReconstruction*.glsl, one per factory
   * scheme of the same name; NoScheme for a factory scheme without a GLSL form.
   */
  enum GLSLScheme
  {
    NoScheme = 0,
    Nearest = 1,
    AlternatingShearedTrilinear = 2,
    Barycentric = 3,
    Trilinear2 = 4,
    CosineBSpline = 5,
    QuinticBoxSpline = 6,
    TwoLatticeCubicBSpline = 7
  };

  /**
   * The GLSL name of each scheme id, in id order (the one list of them):
   * every library defines `BCC_SCHEME_<Name> <id>` for each entry (Defines),
   * and the shaders compare BCC_SCHEME only with these names. A new id goes
   * at the end of GLSLScheme with its entry here; the static_assert after
   * the class checks the order and the count (update its last id).
   */
  struct SchemeName
  {
    GLSLScheme Scheme;
    const char* Name;
  };
  static constexpr SchemeName SchemeNames[] = { { NoScheme, "NONE" }, { Nearest, "NEAREST" },
    { AlternatingShearedTrilinear, "ALTERNATING_SHEARED_TRILINEAR" },
    { Barycentric, "BARYCENTRIC" }, { Trilinear2, "TRILINEAR_2" },
    { CosineBSpline, "COSINE_BSPLINE" }, { QuinticBoxSpline, "QUINTIC_BOX_SPLINE" },
    { TwoLatticeCubicBSpline, "TWO_LATTICE_CUBIC_BSPLINE" } };

  /**
   * The scheme defines of a library: `BCC_SCHEME_<Name> <id>` for every
   * entry of SchemeNames, then `BCC_SCHEME glslScheme` and
   * `BCC_HARDWARE_FILTERING 0|1`.
   */
  static std::string Defines(int glslScheme, bool hardwareFiltering);

  /**
   * How the quintic box spline's GLSL evaluates a sample (the same value, up
   * to rounding, in each): BoxSplineSampleLayout, the coefficients stored like
   * the samples (float) and 32 texel fetches cell by cell along the diagonal;
   * BoxSplineTexelFetches, value and gradient in the frame of the sorted
   * fractions from the paired layout of BoxSplineCoefficients (each float
   * texel a site and its partner as 12-bit fixed point: half the bytes of
   * the samples' layout, 22 texel fetches); BoxSplineLinearFetches, the
   * coefficients as two float sub-lattice grids and the value's 32 weights
   * folded into 16 hardware linear fetches (needs linear filtering), the
   * gradient by 32 texel fetches in the sorted frame.
   */
  enum BoxSplineForm
  {
    BoxSplineSampleLayout = 0,
    BoxSplineTexelFetches = 1,
    BoxSplineLinearFetches = 2
  };

  /** The GLSL scheme id (GLSLScheme) of a factory scheme, NoScheme when it has none. */
  static int SchemeNumber(int scheme);

  /** True when a factory scheme has a GLSL form. */
  static bool IsSupported(int scheme) { return SchemeNumber(scheme) != NoScheme; }

  /** The names of the schemes with a GLSL form, for messages ("nearest, ..."). */
  static const char* SupportedNames();

  /**
   * The library for the factory scheme `scheme`: its Defines(),
   * vtkBCCLatticeSampling.glsl and the scheme's family file; for the
   * quintic box spline, `boxSplineForm` (BoxSplineForm) picks the
   * coefficients' layout and the value's fetches. Empty for a scheme
   * without a GLSL form. The host
   * declares the uniforms (vtkBCCLatticeUniforms.glsl or VTK's custom uniforms).
   */
  static std::string Library(
    int scheme, bool hardwareFiltering, int boxSplineForm = BoxSplineSampleLayout);

  /** The factory number of `name`, or -1 with an error reported as `reporter`. */
  static int SchemeFromName(vtkObject* reporter, const char* name);

  /**
   * The interpolating quintic box spline coefficients of `scalars` (one
   * component, the samples of the BCC volume `image`) at the volume's own
   * sites, in point order, into `coefficients`; with `texels`, also the same
   * set-up's coefficients in the texture layout of `form` in
   * vtkBCCReconstructionBoxSpline.glsl, dims BoxSplineTextureDims, each with
   * P = BoxSplinePadding sites of padding per side holding the CPU
   * evaluator's own coefficients there (its boundary extension), so that the
   * GPU reconstructs what vtkBCCQuinticBoxSplineInterpolator evaluates up to
   * the faces: BoxSplineLinearFetches, the two Cartesian sub-lattices stacked
   * along z (BCC_BOX_SPLINE_SUB_LATTICES), dims (nx + 2P, ny + 2P, 2 B), B
   * the planes of the larger sub-lattice plus 2P; BoxSplineTexelFetches, the
   * paired layout (BCC_BOX_SPLINE_PAIRED), dims (nx + 2P, ny + 2P, about
   * nz / 2 + 2P), each texel an even site and its odd partner quantised to
   * 12 bits over the coefficients' range, `map` (offset, step) giving
   * coefficient = map[0] + map[1] q (0 and 1 for the float layouts). False
   * when the prefilter fails. `progress`, when given, observes the
   * prefilter's ProgressEvents.
   */
  static bool BoxSplineCoefficients(vtkImageData* image, vtkDataArray* scalars,
    vtkFloatArray* coefficients, vtkCommand* progress = nullptr,
    vtkFloatArray* texels = nullptr, int dims[3] = nullptr, int form = BoxSplineTexelFetches,
    float map[2] = nullptr);

  /**
   * The dims of the quintic's texture in the layout of `form` (BoxSplineForm)
   * for the BCC volume `image`, known before any coefficient is computed.
   */
  static void BoxSplineTextureDims(vtkImageData* image, int form, int dims[3]);

  /**
   * Makes `coefficients` report the finite range of `samples` (vtkDataArray's
   * cached range keys, until its next Modified()): VTK's ray caster spreads
   * its transfer-function tables over the uploaded array's range, and the
   * prefiltered coefficients' range can be many times the samples' (the
   * two-lattice spline's near-alternating mode), which would leave the tables
   * too few entries over the data. The texture keeps the true coefficients
   * (float); reconstructed values outside the range take the tables' end
   * values, as a transfer function does beyond its nodes.
   */
  static void ReportSampleRange(vtkDataArray* coefficients, vtkDataArray* samples);

  /** Sites of padding per side of each sub-lattice grid of the quintic's sub-lattice texture. */
  static constexpr int BoxSplinePadding = 3;

  /** Sites of padding per side of each sub-lattice grid of the two-lattice texture. */
  static constexpr int TwoLatticePadding = 3;

  /**
   * The two-lattice cubic B-spline coefficients of `scalars` (one component,
   * the samples of the BCC volume `image`), doubled, in the texture layout of
   * vtkBCCReconstructionTwoLattice.glsl: dims (nx + 2P, ny + 2P, 2 B), B the
   * planes of the larger sub-lattice plus 2P, P = TwoLatticePadding. False
   * when the solve fails. `progress`, when given, observes the solve's
   * ProgressEvents.
   */
  static bool TwoLatticeCoefficients(vtkImageData* image, vtkDataArray* scalars,
    vtkFloatArray* texels, int dims[3], vtkCommand* progress = nullptr);

  /**
   * The z windows of the two-lattice texture (`texels`, `dims`, from
   * TwoLatticeCoefficients) for the ray caster's four-channel texture
   * (BCC_TWO_LATTICE_WINDOWS in vtkBCCReconstructionTwoLattice.glsl): texel
   * (x, y, z) of block s holds the coefficients of texels z - 1 .. z + 2 of
   * the same block at (x, y), the planes beyond a block's ends clamped to it
   * (the shader reads windows at z = 1 .. B - 3 only). `windows`: 4
   * components, dims[0] dims[1] dims[2] tuples. False when `texels` does not
   * hold the dims' texels of an even dims[2].
   */
  static bool TwoLatticeWindows(vtkFloatArray* texels, const int dims[3], vtkFloatArray* windows);

  /**
   * The dims of the two stacked sub-lattice grids with `padding` sites per
   * side (TwoLatticeCoefficients with TwoLatticePadding, the quintic's
   * BoxSplineLinearFetches layout with BoxSplinePadding) of the BCC volume
   * `image`, known before any coefficient is computed.
   */
  static void SubLatticeTextureDims(vtkImageData* image, int padding, int dims[3]);
};

namespace vtkBCCGLSLReconstructionDetail
{
constexpr bool SchemeNamesCoverTheEnum()
{
  using R = vtkBCCGLSLReconstruction;
  constexpr int count = static_cast<int>(sizeof(R::SchemeNames) / sizeof(R::SchemeNames[0]));
  for (int id = 0; id < count; ++id)
  {
    if (R::SchemeNames[id].Scheme != id)
    {
      return false;
    }
  }
  return count == R::TwoLatticeCubicBSpline + 1;
}
}
static_assert(vtkBCCGLSLReconstructionDetail::SchemeNamesCoverTheEnum(),
  "vtkBCCGLSLReconstruction::SchemeNames: one entry per GLSLScheme value, in id order");

#endif
