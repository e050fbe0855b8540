/**
 * @class   vtkBCCImageInterpolator
 * @brief   the thesis's reconstruction schemes on BCC volumes, one per InterpolationMode
 *
 * Mattausch 2003, chapter 3: the schemes built from samples of the lattice's
 * plane stacks, Delaunay tetrahedra and (sheared) cubic cells, selected with
 * SetInterpolationMode() as in vtkImageInterpolator: NEAREST, BILINEAR,
 * SIMPLIFIED_TRILINEAR and BILINEAR_SPATIAL (plane stacks, 3.1-3.2),
 * BARYCENTRIC (Delaunay tetrahedra, 3.3, the default), TRILINEAR_2 and
 * TRILINEAR_6 (cubes, 3.4; TRILINEAR_2 is the linear DC-spline of Domonkos
 * and Csebfalvi, VMV 2010), SHEARED_TRILINEAR and
 * ALTERNATING_SHEARED_TRILINEAR (sheared cells, 3.5-3.6); InterpolationModes
 * documents each one (kernels: bccReconstructionThesis.h,
 * bccReconstructionSheared.h). Every mode interpolates the samples.
 * BILINEAR, SIMPLIFIED_TRILINEAR, BILINEAR_SPATIAL and SHEARED_TRILINEAR
 * are view-dependent: they use the plane stack most perpendicular to
 * ViewDirection (ties to the lower axis) and, for sheared cells, the shear
 * that puts the short cell edges most parallel to the view, so the image
 * pops when either changes (inherent to the schemes, thesis 3.5). The
 * gradients of BILINEAR and
 * SIMPLIFIED_TRILINEAR lack the normal component by construction: shade
 * them with vtkBCCGradientFilter's gradients.
 *
 * @sa vtkBCCInterpolator vtkBCCInterpolatorFactory vtkBCCCosineBSplineInterpolator
 * vtkBCCQuinticBoxSplineInterpolator vtkBCCCartesianInterpolator
 */
#ifndef vtkBCCImageInterpolator_h
#define vtkBCCImageInterpolator_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkBCCInterpolator.h"

#include <memory> // For std::unique_ptr

class VTKBCCFILTERS_EXPORT vtkBCCImageInterpolator : public vtkBCCInterpolator
{
public:
  static vtkBCCImageInterpolator* New();
  vtkTypeMacro(vtkBCCImageInterpolator, vtkBCCInterpolator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The schemes (Mattausch 2003, chapter 3; the names in brackets are
   * vtkBCCInterpolatorFactory's):
   * - NEAREST ("nearest"): the value of the lattice site nearest to the point
   *   (Voronoi-cell reconstruction; bcc::NearestSite breaks ties towards the
   *   primary sub-lattice, then the lower coordinate). Piecewise constant (the
   *   gradient is 0), no linear precision. Support radius: the Voronoi cell's
   *   circumradius (sqrt(5)/4 T for a true BCC lattice of cube edge T).
   * - BILINEAR ("bilinear", thesis 3.1): a BCC lattice is a stack of 2D
   *   Cartesian grids along each axis (spacing T in the plane, T/2 between
   *   planes; the actual spacings for a scaled lattice). A point is projected
   *   along the normal of the plane stack in use (PlaneStackAxis) onto the
   *   nearest plane (a point exactly half-way goes to the upper plane) and
   *   interpolated bilinearly from the four samples of its square in that
   *   plane. The thesis uses it with ray samples placed on the planes, where it
   *   is exact bilinear interpolation; elsewhere it is by nature discontinuous
   *   (it jumps half-way between two planes) and constant along the normal, so
   *   the normal gradient component is 0. No linear precision off the planes.
   * - SIMPLIFIED_TRILINEAR ("simplified-trilinear", thesis 3.1): the
   *   intermediate ray sample of Wan et al. exactly half-way between two
   *   planes. The stack is refined to half the plane distance (planes and
   *   mid-planes, T/4 apart in a true BCC lattice); a point is projected along
   *   the normal onto the nearest plane or mid-plane (a point exactly between
   *   two goes up), then interpolated bilinearly in a plane (4 samples) or, on
   *   a mid-plane, bilinearly from the midpoints of the four short edges of the
   *   sheared cell around it (8 samples; the sheared trilinear interpolation of
   *   3.5 specialised to the mid-plane, with ShearDirections). Exact on planes
   *   and mid-planes, discontinuous between them, constant along the normal
   *   (normal gradient component 0). No linear precision off them.
   * - BILINEAR_SPATIAL ("bilinear-spatial", thesis 3.2, eq. 3.1): bilinear on
   *   the two planes enclosing the point, then linear along the normal with
   *   the distance weights of eq. 3.1 normalised to the plane distance,
   *   S = (1 - t) S_i + t S_i+1. This is trilinear interpolation in a sheared
   *   cell whose shear direction depends on the point. Continuous, linear
   *   precision, 8 samples; the gradient is the exact derivative (on a plane
   *   the one of the layer above it).
   * - BARYCENTRIC ("barycentric", thesis 3.3, the default): linear
   *   interpolation in the Delaunay tetrahedron holding the point
   *   (bcc::LocateTetrahedron: exact, with deterministic tie-breaking on faces,
   *   edges and vertices). Continuous, linear precision; the gradient is
   *   constant in each tetrahedron (on a shared face the located tetrahedron's
   *   is returned). Support radius: the longest tetrahedron edge (T for a true
   *   BCC lattice).
   * - TRILINEAR_2, TRILINEAR_6 ("trilinear-2", "trilinear-6", thesis 3.4): the
   *   largest cube without other samples inside is the intersection of the
   *   primary and the secondary cell holding the point (edge T/2; the octant
   *   of the barycentric scheme). Two of its corners are lattice sites; each of
   *   the six others is interpolated first, from the two nearest sites a, b of
   *   one sub-lattice (T/2 away, on either side along one axis) as (a + b) / 2
   *   with TRILINEAR_2, or with TRILINEAR_6 from a, b and the four sites c..f
   *   of the other sub-lattice (T/sqrt(2) away), i.e. linearly in the
   *   octahedron around the edge a-b. The thesis's "weights proportional to
   *   the distance" are read as inverse-distance weights with the actual
   *   physical distances (true BCC: 0.2071 for a, b and 0.1464 for c..f); any
   *   weights equal within a, b and within c..f that sum to 1 reproduce linear
   *   fields, and these do. The corners are then interpolated trilinearly: a
   *   continuous, piecewise cubic reconstruction with linear precision; the
   *   gradient is the exact derivative (on a cube face the one of the cube
   *   above it).
   *   Relation to the DC-splines of Domonkos and Csebfalvi ("DC-Splines:
   *   Revisiting the Trilinear Interpolation on the Body-Centered Cubic
   *   Lattice", VMV 2010): the paper builds its reconstruction as a Discrete
   *   filter (filling the missing points of the Cartesian lattice of spacing
   *   T/2 from the BCC samples) convolved with a Continuous filter (the
   *   trilinear B-spline of that lattice), and evaluates it with six trilinear
   *   fetches per sample. The linear DC-spline is TRILINEAR_2, not
   *   TRILINEAR_6: each missing corner is the plain average of the two samples
   *   at the ends of the sub-lattice edge it bisects (as in the shader function
   *   reconstructDC of the public Voreen-based raycaster
   *   Elima85/bccfccraycaster). TRILINEAR_6 is the thesis's 6-sample option, a
   *   different discrete filter.
   * - SHEARED_TRILINEAR ("sheared-trilinear", thesis 3.5): the BCC lattice is
   *   a sheared and scaled Cartesian lattice. Trilinear interpolation in
   *   sheared cubic cells between two adjacent planes of the stack in use:
   *   first along the four short cell edges (nearest-neighbour pairs), then
   *   bilinearly in the plane, with the same ShearDirections for all cells.
   *   Continuous, linear precision; the gradient is the exact derivative inside
   *   a cell (one-sided on cell borders). Support radius: the longest diagonal
   *   of the current sheared cells.
   * - ALTERNATING_SHEARED_TRILINEAR ("alternating-sheared-trilinear", thesis
   *   3.6 "alternative sheared trilinear interpolation", also accepted by that
   *   old name): the same sheared trilinear interpolation in cells fixed by the
   *   storage order instead of the view: the shear planes are the planes of
   *   constant k and the shear directions alternate, +x+y above even planes and
   *   -x-y above odd ones. It is computed as the thesis does for 3D textures:
   *   the storage indices (i, j, k) (eq. 1.9 layout) are read as a Cartesian
   *   grid, the resample location in index coordinates is inverse-sheared by
   *   the tent offset o(z) of eq. 3.4 (eq. 3.5: (i - o, j - o, k)) and one
   *   standard trilinear interpolation on the index grid follows (no per-point
   *   allocation or cell search; the eight samples are read directly from the
   *   sample buffer when the cell lies in the volume, and through the
   *   out-of-domain policy near the boundary). View-independent; continuous,
   *   linear precision. Support radius: the longest diagonal of those cells.
   */
  enum InterpolationModes
  {
    NEAREST = 0,
    BILINEAR,
    SIMPLIFIED_TRILINEAR,
    BILINEAR_SPATIAL,
    BARYCENTRIC,
    TRILINEAR_2,
    TRILINEAR_6,
    SHEARED_TRILINEAR,
    ALTERNATING_SHEARED_TRILINEAR,
    NUMBER_OF_INTERPOLATION_MODES
  };

  ///@{
  /**
   * The scheme (default BARYCENTRIC). A value outside the enum is refused
   * with an error and leaves the mode unchanged. Changing it after
   * Initialize() takes effect at once.
   */
  void SetInterpolationMode(int mode);
  int GetInterpolationMode() override { return this->InterpolationMode; }
  void SetInterpolationModeToNearest() { this->SetInterpolationMode(NEAREST); }
  void SetInterpolationModeToBilinear() { this->SetInterpolationMode(BILINEAR); }
  void SetInterpolationModeToSimplifiedTrilinear()
  {
    this->SetInterpolationMode(SIMPLIFIED_TRILINEAR);
  }
  void SetInterpolationModeToBilinearSpatial() { this->SetInterpolationMode(BILINEAR_SPATIAL); }
  void SetInterpolationModeToBarycentric() { this->SetInterpolationMode(BARYCENTRIC); }
  void SetInterpolationModeToTrilinear2() { this->SetInterpolationMode(TRILINEAR_2); }
  void SetInterpolationModeToTrilinear6() { this->SetInterpolationMode(TRILINEAR_6); }
  void SetInterpolationModeToShearedTrilinear() { this->SetInterpolationMode(SHEARED_TRILINEAR); }
  void SetInterpolationModeToAlternatingShearedTrilinear()
  {
    this->SetInterpolationMode(ALTERNATING_SHEARED_TRILINEAR);
  }
  ///@}

  ///@{
  /**
   * Properties of the current mode (see the class description).
   */
  bool GetIsViewDependent() override;
  bool GetIsInterpolating() override { return true; }
  bool GetHasLinearPrecision() override;
  double GetSupportRadius() override;
  /** The schemes read the volume's own array (no copy). */
  bool GetNeedsDoubleSamples() override { return false; }
  ///@}

  /**
   * The axis (0, 1, 2) normal to the plane stack the view-dependent modes
   * use, chosen from ViewDirection: the largest absolute component, ties to
   * the lower axis.
   */
  vtkGetMacro(PlaneStackAxis, int);

  /**
   * Shear directions (+1 / -1) of the sheared cells of SIMPLIFIED_TRILINEAR
   * and SHEARED_TRILINEAR along the two in-plane axes (a + 1) % 3 and
   * (a + 2) % 3 of the plane stack a, chosen from ViewDirection.
   */
  vtkGetVector2Macro(ShearDirections, int);

protected:
  vtkBCCImageInterpolator();
  ~vtkBCCImageInterpolator() override;

  bool Prepare() override;
  void EvaluateRange(
    vtkIdType n, const double* xyz, double* values, double* gradients) const override;
  void ViewDirectionChanged() override;

  int InterpolationMode;
  int PlaneStackAxis;
  int ShearDirections[2];

private:
  vtkBCCImageInterpolator(const vtkBCCImageInterpolator&) = delete;
  void operator=(const vtkBCCImageInterpolator&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
