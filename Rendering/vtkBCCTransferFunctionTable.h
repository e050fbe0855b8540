/**
 * @class   vtkBCCTransferFunctionTable
 * @brief   the transfer-function tables of the BCC volume mappers, sampled one way
 *
 * Turns the functions of a vtkVolumeProperty (or single
 * vtkColorTransferFunction / vtkPiecewiseFunction objects) into
 * bcc::TransferFunctionTable tables, colour-and-extinction samples for
 * pre-integration, or RGBA texels for a GPU texture, all with the bin
 * convention of bccTransferFunctionTable.h: B equal bins over the scalar
 * interval [lo, hi], the function's value at each bin centre
 * lo + (b + 0.5)(hi - lo) / B, linear between centres and constant in the
 * outer half bins. A table uploaded as a B-texel texture with linear
 * filtering and clamp-to-edge is therefore read at the plain texture
 * coordinate u = (s - lo) / (hi - lo), the convention of VTK's volume
 * textures (vtkVolumeTexture: a texel's value belongs to its centre).
 *
 * The interval is the caller's choice. The mappers that normalise their
 * scalars (projected tetrahedra, texture slicing) cover the finite range of
 * the mapped array with the bins (Tabulate(), TabulateColour(),
 * TabulateRGBA(), TabulateColourAndExtinction()): their attributes lie in
 * it, and it is the [0, 1] of the pre-integration bins. The reference ray
 * caster reconstructs values outside the data's range (an analytic field has
 * no data range at all), so it places each function's table on the
 * function's own node range, with the end bins centred on the end nodes
 * (TabulateOverRange(), TabulateColourOverRange()): the samples are those of
 * VTK's GetTable over the range, and clamping outside the range gives the
 * function's end values as the function itself does.
 *
 * The colour of a property component is its grey transfer function when
 * the component has one colour channel, else its RGB transfer function
 * (the rule of VTK's mappers); an empty function tabulates as zeros. Opacity
 * correction follows Max 1995 (bcc::CorrectOpacity).
 *
 * Not a vtkObject: static functions only.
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
