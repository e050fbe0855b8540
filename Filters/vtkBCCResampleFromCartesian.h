/**
 * @class   vtkBCCResampleFromCartesian
 * @brief   resamples a Cartesian vtkImageData onto a BCC lattice
 *
 * Input: a Cartesian vtkImageData (a BCC volume is refused) with at least 2
 * samples per axis, positive spacing and the identity direction matrix; any
 * scalar type and number of components. Output: a vtkBCCImageData covering
 * the input's physical box (origin the box minimum, extent from 0), by
 * TRILINEAR (default) or interpolating cubic B-spline Method. Sizing, with
 * box lengths L = (n - 1) h:
 * - SPACING_FACTOR (default): T = SpacingFactor h (sx = f hx, sy = f hy,
 *   sz = f hz / 2) and as many samples as fit: nx = floor(Lx / sx - 0.5) + 1,
 *   ny likewise, nz = floor(Lz / sz) + 1. The default f = sqrt(2) gives the
 *   equivalent BCC lattice (Theussl et al., "Optimal regular volume
 *   sampling", IEEE Visualization 2001: 29.3% fewer samples).
 * - DIMENSIONS: OutputDimensions filling the box as vtkBCCAnalyticSource
 *   does: sx = Lx / (nx - 0.5), sy = Ly / (ny - 0.5), sz = Lz / (nz - 1).
 * OutputScalarType -1 (default) keeps the input's type (integers rounded and
 * clamped), or VTK_FLOAT / VTK_DOUBLE. The output records the input grid in
 * field data (AddCartesianGrid), so that vtkBCCResampleToCartesian's
 * SOURCE_GRID size mode resamples back onto exactly that grid.
 *
 * @sa vtkBCCResampleToCartesian vtkBCCImageData
 */
#ifndef vtkBCCResampleFromCartesian_h
#define vtkBCCResampleFromCartesian_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkBCCResampler.h"

#include <string> // For GetCartesianGrid

class vtkDataObject;
class vtkImageData;

class VTKBCCFILTERS_EXPORT vtkBCCResampleFromCartesian : public vtkBCCResampler
{
public:
  static vtkBCCResampleFromCartesian* New();
  vtkTypeMacro(vtkBCCResampleFromCartesian, vtkBCCResampler);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    TRILINEAR = 0,
    CUBIC_BSPLINE = 1
  };

  ///@{
  /**
   * Reconstruction of the Cartesian input (default TRILINEAR):
   * - TRILINEAR: exact on (multi)linear fields. Reads the input samples in
   *   place (an array in another layout than the standard one is first copied
   *   into one of its own type) and allocates nothing else of the volume's
   *   size: each output sample's input cell and weights are computed where
   *   they are used.
   * - CUBIC_BSPLINE: the interpolating cubic B-spline (Unser, "Splines: a
   *   perfect fit for signal and image processing", IEEE Signal Processing
   *   Magazine 16(6), 1999), the same spline as vtkBCCCartesianInterpolator's
   *   cubic B-spline ("cc-cubic-bspline", bccReconstructionCartesian.h): the
   *   input is prefiltered into B-spline coefficients along x, y and z (one
   *   tridiagonal sweep per line) with the point-symmetric boundary extension
   *   s[-m] = 2 s[0] - s[m], and the coefficients are extended the same way.
   *   The output samples are therefore point values of that CC field, next to
   *   the faces too; the spline reproduces the input samples at grid points,
   *   linear fields everywhere in the bounds and cubics away from the faces
   *   (the boundary's influence decays like |z1|^d = 0.268^d at d samples from
   *   it, z1 = sqrt(3) - 2 the prefilter's pole). The coefficients take
   *   one array of the input's size, prefiltered in place, in the type of
   *   CoefficientScalarType.
   *
   * Non-finite input samples do not stop the filter: with TRILINEAR, NaN/Inf
   * reach exactly the outputs that give them a non-zero weight (those within
   * one input spacing along every axis). The cubic B-spline's cardinal function
   * has infinite support (the prefilter is recursive), so one non-finite sample
   * makes every output non-finite. Integer outputs store NaN as 0.
   */
  vtkSetClampMacro(Method, int, TRILINEAR, CUBIC_BSPLINE);
  vtkGetMacro(Method, int);
  void SetMethodToTrilinear() { this->SetMethod(TRILINEAR); }
  void SetMethodToCubicBSpline() { this->SetMethod(CUBIC_BSPLINE); }
  ///@}

  ///@{
  /**
   * The scalar type of the CUBIC_BSPLINE coefficients (as
   * vtkImageBSplineCoefficients' OutputScalarType): VTK_FLOAT, VTK_DOUBLE, or
   * -1 (default) for automatic: float, unless the output is double or the
   * input is of a type float does not hold exactly (double, 32- and 64-bit
   * integers), so that a double output is computed in double throughout.
   * ComputeCoefficientType() gives the type used for an input scalar type.
   */
  vtkSetMacro(CoefficientScalarType, int);
  vtkGetMacro(CoefficientScalarType, int);
  void SetCoefficientScalarTypeToFloat() { this->SetCoefficientScalarType(VTK_FLOAT); }
  void SetCoefficientScalarTypeToDouble() { this->SetCoefficientScalarType(VTK_DOUBLE); }
  void SetCoefficientScalarTypeToAutomatic() { this->SetCoefficientScalarType(-1); }
  int ComputeCoefficientType(int inputScalarType) const;
  ///@}

  ///@{
  /**
   * The field-data record of the Cartesian grid a BCC volume was resampled
   * from: a vtkDoubleArray named GetCartesianGridArrayName()
   * ("BCCCartesianGrid") of 22 values: the record version (1), the grid's
   * dimensions (3), the position of its first sample (3) and its spacing
   * (3), then the whole extent (6), origin (3) and spacing (3) of the BCC
   * volume it describes.
   *
   * AddCartesianGrid() records the grid on a BCC volume of the given whole
   * extent, origin and spacing. GetCartesianGrid() returns 1 and the grid
   * when `object` carries a valid record made for a BCC volume of exactly
   * that geometry (origin and spacing within 1e-9 of the spacing), 0 when it
   * carries none or one made for another geometry, and -1 with the reason in
   * `error` when the array is malformed (wrong type or size, another
   * version, non-integral or non-positive dimensions, non-finite values,
   * non-positive spacing). The short form checks the record against the
   * image's own extent, origin and spacing.
   */
  static const char* GetCartesianGridArrayName();
  static void AddCartesianGrid(vtkImageData* bcc, const int bccExtent[6],
    const double bccOrigin[3], const double bccSpacing[3], const int dims[3],
    const double origin[3], const double spacing[3]);
  static bool GetCartesianGrid(vtkImageData* bcc, int dims[3], double origin[3], double spacing[3]);
#ifndef __VTK_WRAP__
  static int GetCartesianGrid(vtkDataObject* object, const int bccExtent[6],
    const double bccOrigin[3], const double bccSpacing[3], int dims[3], double origin[3],
    double spacing[3], std::string* error);
#endif
  ///@}

protected:
  vtkBCCResampleFromCartesian();
  ~vtkBCCResampleFromCartesian() override;

  bool ComputeOutputGeometry(const int inExtent[6], const double inOrigin[3],
    const double inSpacing[3], int dims[3], double origin[3], double spacing[3]) override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Method = TRILINEAR;
  int CoefficientScalarType = -1;

private:
  vtkBCCResampleFromCartesian(const vtkBCCResampleFromCartesian&) = delete;
  void operator=(const vtkBCCResampleFromCartesian&) = delete;
};

#endif
