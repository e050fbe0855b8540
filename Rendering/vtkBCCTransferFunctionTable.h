/**
 * @class   vtkBCCTransferFunctionTable
 * @brief   the transfer-function tables of the BCC volume mappers, sampled one way
 *
 * Turns the functions of a vtkVolumeProperty (or single
 * vtkColorTransferFunction / vtkPiecewiseFunction objects) into
 * bcc::TransferFunctionTable tables, colour-and-extinction samples for
 * pre-integration, or RGBA texels, all with the bin convention of
 * bccTransferFunctionTable.h: B equal bins over [lo, hi], the function's
 * value at each bin centre lo + (b + 0.5)(hi - lo) / B, linear between
 * centres, constant in the outer half bins; so a B-texel texture with linear
 * filtering and clamp-to-edge is read at u = (s - lo) / (hi - lo), as VTK's
 * volume textures are (vtkVolumeTexture). The mappers that normalise their
 * scalars cover the mapped array's finite range (Tabulate(),
 * TabulateColour(), TabulateRGBA(), TabulateColourAndExtinction()); the
 * reference ray caster, which reconstructs values outside the data's range,
 * places each table on the function's node range with the end bins centred
 * on the end nodes (TabulateOverRange(), TabulateColourOverRange(): VTK's
 * GetTable samples). A component's colour is its grey function when it has
 * one colour channel, else its RGB function (VTK's rule); an empty function
 * tabulates as zeros. Opacity correction follows Max 1995
 * (bcc::CorrectOpacity). Not a vtkObject: static functions only.
 *
 * @sa bccTransferFunctionTable.h bccPreIntegration.h vtkVolumeProperty
 */
#ifndef vtkBCCTransferFunctionTable_h
#define vtkBCCTransferFunctionTable_h

#include "bccTransferFunctionTable.h" // For bcc::TransferFunctionTable
#include "vtkBCCRenderingModule.h"    // For export macro

#include <vector> // For the RGBA texels

class vtkColorTransferFunction;
class vtkPiecewiseFunction;
class vtkVolumeProperty;

namespace bcc
{
struct TransferFunctionSamples;
}

class VTKBCCRENDERING_EXPORT vtkBCCTransferFunctionTable
{
public:
  ///@{
  /**
   * `function` tabulated on `bins` bins over [lo, hi] (3 components for a
   * colour function, 1 for a piecewise one); the table clamps outside
   * [lo, hi] when the function does (its Clamping). Zeros for a null or
   * empty function or bins < 1.
   */
  static bcc::TransferFunctionTable Tabulate(
    vtkColorTransferFunction* function, double lo, double hi, int bins);
  static bcc::TransferFunctionTable Tabulate(
    vtkPiecewiseFunction* function, double lo, double hi, int bins);
  ///@}

  ///@{
  /**
   * As Tabulate(), placed on the function's own node range [x0, x1]: the
   * first and last bin centres lie on x0 and x1 (the table covers half a
   * bin beyond each), so the bins sample the function where VTK's
   * GetTable(x0, x1, bins) does and a clamped lookup outside the range
   * gives the function's end values.
   */
  static bcc::TransferFunctionTable TabulateOverRange(vtkColorTransferFunction* function, int bins);
  static bcc::TransferFunctionTable TabulateOverRange(vtkPiecewiseFunction* function, int bins);
  ///@}

  ///@{
  /**
   * The colour of `component` of `property` (3 components; grey or RGB,
   * class doc) over [lo, hi], or placed on the colour function's own range
   * as TabulateOverRange() places it.
   */
  static bcc::TransferFunctionTable TabulateColour(
    vtkVolumeProperty* property, int component, double lo, double hi, int bins);
  static bcc::TransferFunctionTable TabulateColourOverRange(
    vtkVolumeProperty* property, int component, int bins);
  ///@}

  /**
   * RGBA texels (4 floats per bin, colour not premultiplied, all clamped to
   * [0, 1]) of `component` of `property` over [lo, hi]: the colour and the
   * scalar opacity, the opacity corrected from the property's
   * ScalarOpacityUnitDistance to `sampleDistance` (bcc::CorrectOpacity; not
   * corrected when sampleDistance <= 0).
   */
  static std::vector<float> TabulateRGBA(vtkVolumeProperty* property, int component, double lo,
    double hi, int bins, double sampleDistance);

  /**
   * Colour (clamped to [0, 1]) and extinction of `component` of `property`
   * on `bins` bins over [lo, hi], the input of bcc::PreIntegrationTable: the
   * extinction tau = -ln(1 - alpha) / d_ref of the scalar opacity alpha over
   * the ScalarOpacityUnitDistance d_ref (1 when that is not positive;
   * bcc::ExtinctionFromOpacity).
   */
  static void TabulateColourAndExtinction(vtkVolumeProperty* property, int component, double lo,
    double hi, int bins, bcc::TransferFunctionSamples& samples);

private:
  vtkBCCTransferFunctionTable() = delete;
};

#endif
