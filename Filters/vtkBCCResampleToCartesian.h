/**
 * @class   vtkBCCResampleToCartesian
 * @brief   resamples a BCC volume onto a Cartesian vtkImageData
 *
 * Input: a BCC volume (a vtkBCCImageData, or a vtkImageData carrying the
 * lattice description); a Cartesian input is refused with an error. Output:
 * a plain vtkImageData covering the bounds of the BCC samples (origin their
 * minimum corner, extent from 0). SizeMode: SOURCE_GRID (default) restores
 * exactly the grid vtkBCCResampleFromCartesian recorded in field data;
 * SPACING_FACTOR (default 1/sqrt(2): the equivalent Cartesian grid of
 * Theussl et al., "Optimal regular volume sampling", IEEE Visualization
 * 2001) and DIMENSIONS size it from the samples' bounds.
 *
 * Method: BARYCENTRIC (default; exact on linear fields, extrapolated
 * linearly in the lattice's jagged boundary layer) or NEAREST. Instead, any
 * BCC scheme can reconstruct every component, by number (Scheme,
 * vtkBCCInterpolatorFactory numbering; -1, the default, uses Method) or as a
 * configured object (SetInterpolator(), which takes precedence); its
 * out-of-domain policy decides the points that need samples beyond the
 * volume. OutputScalarType -1 (default) keeps the input's type (integers
 * rounded and clamped, NaN stored as 0), or VTK_FLOAT / VTK_DOUBLE.
 * Non-finite samples reach the outputs that give them a non-zero weight.
 *
 * @sa vtkBCCResampleFromCartesian vtkBCCImageData
 */
#ifndef vtkBCCResampleToCartesian_h
#define vtkBCCResampleToCartesian_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkBCCResampler.h"
#include "vtkSmartPointer.h" // For the interpolator

class vtkBCCImageData;
class vtkDataObject;
class vtkBCCInterpolator;
class vtkDataArray;

class VTKBCCFILTERS_EXPORT vtkBCCResampleToCartesian : public vtkBCCResampler
{
public:
  static vtkBCCResampleToCartesian* New();
  vtkTypeMacro(vtkBCCResampleToCartesian, vtkBCCResampler);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * SizeMode of this direction in addition to vtkBCCResampler's.
   */
  enum CartesianSizeModes
  {
    SOURCE_GRID = 2
  };

  ///@{
  /**
   * How the output is sized (default SOURCE_GRID):
   * - SOURCE_GRID (default): the Cartesian grid the input was resampled from,
   *   as vtkBCCResampleFromCartesian records it in field data
   *   (vtkBCCResampleFromCartesian::GetCartesianGrid): exactly its dimensions,
   *   spacing and first-sample position (the output extent starts at 0). The
   *   record applies only to the BCC whole extent, origin and spacing it was
   *   made for; without an applicable record this is SPACING_FACTOR. The
   *   record is field data, which exists once the input has executed, so in
   *   this mode RequestInformation() brings the input up to date (the whole
   *   volume, which RequestData() needs anyway). A malformed record is an
   *   error.
   * - SPACING_FACTOR: spacing h = f (sx, sy, 2 sz), and
   *   n = floor(L / h) + 1 samples per axis (L = the sample bounds' length).
   *   The default f = 1/sqrt(2) gives the Cartesian grid equivalent to the BCC
   *   lattice (Theussl et al., "Optimal regular volume sampling", IEEE
   *   Visualization 2001), the inverse of vtkBCCResampleFromCartesian's
   *   default in spacing: BCC 45x45x90 (T = sqrt(2)) -> 63^3 with h = 1 (the
   *   BCC samples' bounds are smaller than the box of the Cartesian grid they
   *   came from, so planes are lost; SOURCE_GRID keeps them).
   * - DIMENSIONS: OutputDimensions (default 64 64 64) samples from the
   *   minimum to the maximum of the bounds, h = L / (n - 1).
   */
  vtkSetClampMacroOverride(SizeMode, int, SPACING_FACTOR, SOURCE_GRID);
  void SetSizeModeToSourceGrid() { this->SetSizeMode(SOURCE_GRID); }
  ///@}

  /**
   * Whether the last RequestInformation()/RequestData() resampled onto the
   * recorded Cartesian grid (SizeMode SOURCE_GRID with an applicable
   * record).
   */
  vtkGetMacro(UsedSourceGrid, bool);

  enum Methods
  {
    NEAREST = 0,
    BARYCENTRIC = 1
  };

  ///@{
  /**
   * Reconstruction of the BCC input (default BARYCENTRIC):
   * - BARYCENTRIC (default): linear interpolation in the Delaunay tetrahedron
   *   containing the point (bccLattice.h LocateTetrahedron), exact on linear
   *   fields. The bounds of the samples are a box but the union of the
   *   tetrahedra is not (the lattice's boundary is jagged: even planes end sx/2
   *   before odd ones in x and y, odd planes start sx/2 later): a point outside
   *   every tetrahedron of the volume (in that boundary layer or beyond the
   *   bounds) is extrapolated linearly from the tetrahedron that holds the
   *   point clamped one doubled lattice unit (half a sample) inside the box
   *   (two or three units near edges and corners): exact on linear fields,
   *   and like any extrapolation it may leave the samples' value range there
   *   (integer output types are clamped to theirs). Where the volume is too
   *   thin for such a tetrahedron, the point takes its nearest sample. This
   *   decides the outermost planes of a SOURCE_GRID output, which may lie up
   *   to one BCC spacing beyond the samples' bounds.
   * - NEAREST: the nearest sample (bcc::NearestSampleInExtent).
   */
  vtkSetClampMacro(Method, int, NEAREST, BARYCENTRIC);
  vtkGetMacro(Method, int);
  void SetMethodToNearest() { this->SetMethod(NEAREST); }
  void SetMethodToBarycentric() { this->SetMethod(BARYCENTRIC); }
  ///@}

  ///@{
  /**
   * The reconstruction scheme (a BCC scheme of vtkBCCInterpolatorFactory), or
   * -1 (default) for Method. Ignored while an interpolator is set.
   */
  vtkSetClampMacro(Scheme, int, -1, VTK_INT_MAX);
  vtkGetMacro(Scheme, int);
  ///@}

  ///@{
  /**
   * A configured BCC interpolator to use instead of Scheme and Method
   * (default none).
   */
  void SetInterpolator(vtkBCCInterpolator* interpolator);
  vtkBCCInterpolator* GetInterpolator();
  ///@}

  vtkMTimeType GetMTime() override;

protected:
  vtkBCCResampleToCartesian();
  ~vtkBCCResampleToCartesian() override;

  bool ComputeOutputGeometry(const int inExtent[6], const double inOrigin[3],
    const double inSpacing[3], int dims[3], double origin[3], double spacing[3]) override;

  bool OutputIsBCC(int port) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Method = BARYCENTRIC;
  int Scheme = -1;

private:
  vtkBCCResampleToCartesian(const vtkBCCResampleToCartesian&) = delete;
  void operator=(const vtkBCCResampleToCartesian&) = delete;

  // The recorded Cartesian grid of `input` for the BCC geometry given, into
  // SourceGrid*; false (after an error) for a malformed record.
  bool FindSourceGrid(vtkDataObject* input, const int extent[6], const double origin[3],
    const double spacing[3]);

  bool UsedSourceGrid = false;
  bool HasSourceGrid = false;
  int SourceGridDimensions[3] = { 1, 1, 1 };
  double SourceGridOrigin[3] = { 0.0, 0.0, 0.0 };
  double SourceGridSpacing[3] = { 1.0, 1.0, 1.0 };

  bool ResampleWithScheme(vtkBCCImageData* input, const double origin[3],
    const double spacing[3], const int outExtent[6], vtkDataArray* values);

  vtkSmartPointer<vtkBCCInterpolator> Interpolator;
};

#endif
