/**
 * @class   vtkBCCSliceRepresentation
 * @brief   ParaView's "Slice" representation of image data, BCC-correct
 *
 * The "Slice" representation of image data when the BCCVolume plugin is
 * loaded: a vtkImageSliceRepresentation (one axis-aligned slice, SliceMode
 * XY/YZ/XZ and the Slice index) that, on a BCC volume
 * (vtkBCCImageData::HasLatticeDescription, so also the plain vtkImageData
 * ParaView delivers), shows the BCC reconstruction on the slice plane instead
 * of extracting a plane of the sample array (vtkExtractVOI, which reads BCC
 * samples as a Cartesian grid). Cartesian image data is sliced as by the
 * superclass.
 *
 * The slice is one plane of the grid vtkBCCResampleToCartesian makes of the
 * volume (by default the equivalent Cartesian grid, spacing
 * (sx, sy, 2 sz) / sqrt(2); Theussl et al., IEEE Visualization 2001),
 * computed for that plane only with the Scheme (default barycentric). The
 * Slice index keeps its meaning on the input's index grid (ParaView's slider
 * range): index s along axis a is the position origin[a] + s spacing[a],
 * clamped to the extent, and the slice is the Cartesian plane nearest to it.
 * The coloured array is resampled, all components, under its own name. A
 * piece of a split BCC volume (MPI) is refused with an error.
 *
 * @sa vtkBCCResampleToCartesian vtkImageSliceRepresentation vtkBCCVolumeRepresentation
 */
#ifndef vtkBCCSliceRepresentation_h
#define vtkBCCSliceRepresentation_h

#include "vtkBCCParaViewRenderingModule.h" // For export macro
#include "vtkImageSliceRepresentation.h"
#include "vtkNew.h" // For the resampler

class vtkBCCResampleToCartesian;

class VTKBCCPARAVIEWRENDERING_EXPORT vtkBCCSliceRepresentation : public vtkImageSliceRepresentation
{
public:
  static vtkBCCSliceRepresentation* New();
  vtkTypeMacro(vtkBCCSliceRepresentation, vtkImageSliceRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The reconstruction on BCC volumes, a vtkBCCInterpolatorFactory scheme
   * (default BARYCENTRIC; any scheme of the factory, as in
   * vtkBCCResampleToCartesian).
   */
  void SetScheme(int scheme);
  int GetScheme() { return this->Scheme; }
  ///@}

  /**
   * 1 when the last update resampled a BCC volume, 0 for Cartesian data (or
   * nothing yet).
   */
  int GetSlicingBCC() { return this->SlicingBCC ? 1 : 0; }

protected:
  vtkBCCSliceRepresentation();
  ~vtkBCCSliceRepresentation() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  /** The resampled plane of the BCC volume `input` into SliceData; false after an error. */
  bool SliceBCC(vtkImageData* input);

  int Scheme;
  bool SlicingBCC = false;
  vtkNew<vtkBCCResampleToCartesian> Resampler;

  vtkBCCSliceRepresentation(const vtkBCCSliceRepresentation&) = delete;
  void operator=(const vtkBCCSliceRepresentation&) = delete;
};

#endif
