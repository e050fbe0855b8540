/**
 * @class   vtkBCCResampler
 * @brief   superclass of the resamplers between the Cartesian and BCC lattices
 *
 * Holds what vtkBCCResampleFromCartesian and vtkBCCResampleToCartesian share:
 * the output sizing (SizeMode, SpacingFactor, OutputDimensions), the output
 * scalar type, and two pipeline passes. RequestInformation() asks the
 * subclass for the output geometry (ComputeOutputGeometry()) and announces
 * it with the output's active scalar type and components;
 * RequestUpdateExtent() requests the whole input, because an output sample
 * may need any input sample (prefilters are global). Each subclass documents
 * what SpacingFactor and OutputDimensions mean for its direction and sets
 * their defaults.
 */
#ifndef vtkBCCResampler_h
#define vtkBCCResampler_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkBCCImageAlgorithm.h"

class VTKBCCFILTERS_EXPORT vtkBCCResampler : public vtkBCCImageAlgorithm
{
public:
  vtkTypeMacro(vtkBCCResampler, vtkBCCImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SizeModes
  {
    SPACING_FACTOR = 0,
    DIMENSIONS = 1
  };

  ///@{
  /**
   * How the output is sized (default SPACING_FACTOR): by a spacing relative
   * to the input's (SpacingFactor) or by OutputDimensions.
   */
  vtkSetClampMacro(SizeMode, int, SPACING_FACTOR, DIMENSIONS);
  vtkGetMacro(SizeMode, int);
  void SetSizeModeToSpacingFactor() { this->SetSizeMode(SPACING_FACTOR); }
  void SetSizeModeToDimensions() { this->SetSizeMode(DIMENSIONS); }
  ///@}

  ///@{
  /**
   * Output spacing relative to the input's (> 0; see the subclass).
   */
  vtkSetMacro(SpacingFactor, double);
  vtkGetMacro(SpacingFactor, double);
  ///@}

  ///@{
  /**
   * Output samples per axis for SizeMode DIMENSIONS.
   */
  vtkSetVector3Macro(OutputDimensions, int);
  vtkGetVector3Macro(OutputDimensions, int);
  ///@}

  ///@{
  /**
   * -1 (default) for the input's scalar type (rounded to nearest and
   * clamped to the type's range for integer types, so a uint8 volume stays
   * 1 byte per sample), VTK_FLOAT or VTK_DOUBLE.
   */
  vtkSetMacro(OutputScalarType, int);
  vtkGetMacro(OutputScalarType, int);
  void SetOutputScalarTypeToFloat() { this->SetOutputScalarType(VTK_FLOAT); }
  void SetOutputScalarTypeToDouble() { this->SetOutputScalarType(VTK_DOUBLE); }
  void SetOutputScalarTypeToInputType() { this->SetOutputScalarType(-1); }
  ///@}

protected:
  vtkBCCResampler();
  ~vtkBCCResampler() override;

  /**
   * The output lattice for an input of the given whole extent, origin and
   * spacing; false (after an error message) when it cannot be made.
   */
  virtual bool ComputeOutputGeometry(const int inExtent[6], const double inOrigin[3],
    const double inSpacing[3], int dims[3], double origin[3], double spacing[3]) = 0;

  /**
   * Stores per-axis sample counts (computed in double so they cannot
   * overflow) in dims; false with an error beyond 2^40 samples in all.
   */
  bool StoreDimensions(const double count[3], int dims[3]);

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int SizeMode = SPACING_FACTOR;
  double SpacingFactor = 1.0;
  int OutputDimensions[3] = { 1, 1, 1 };
  int OutputScalarType = -1;

private:
  vtkBCCResampler(const vtkBCCResampler&) = delete;
  void operator=(const vtkBCCResampler&) = delete;
};

#endif
