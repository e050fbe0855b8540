#include "vtkBCCTransferFunctionTable.h"

#include "bccPreIntegration.h"
#include "vtkColorTransferFunction.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <algorithm>

namespace
{
/**
 * `function` on `bins` bins over [lo, hi] whose first and last centres are
 * `first` and `last`: VTK's GetTable samples [first, last] at
 * first + i (last - first) / (n - 1), which are the bin centres.
 */
template <typename Function>
bcc::TransferFunctionTable Sample(Function* function, double lo, double hi, double first,
  double last, int bins, int components)
{
  bcc::TransferFunctionTable table;
  table.Reset(lo, hi, bins, components);
  if (!function || function->GetSize() == 0 || table.Bins == 0)
  {
    return table;
  }
  table.Clamp = function->GetClamping() != 0;
  table.Span[0] = first;
  table.Span[1] = last;
  function->GetTable(first, last, table.Bins, table.Values.data());
  return table;
}

/** Bins covering [lo, hi]. */
template <typename Function>
bcc::TransferFunctionTable SampleOver(
  Function* function, double lo, double hi, int bins, int components)
{
  const double halfBin = bins > 0 ? 0.5 * (hi - lo) / bins : 0.0;
  return Sample(function, lo, hi, lo + halfBin, hi - halfBin, bins, components);
}

/**
 * Bins whose first and last centres are the function's first and last
 * nodes (the table reaches half a bin beyond them).
 */
template <typename Function>
bcc::TransferFunctionTable SampleOverRange(Function* function, int bins, int components)
{
  double range[2] = { 0.0, 0.0 };
  if (function && function->GetSize() > 0)
  {
    function->GetRange(range);
  }
  if (bins < 2)
  {
    return SampleOver(function, range[0], range[1], bins, components);
  }
  const double halfBin = 0.5 * (range[1] - range[0]) / (bins - 1);
  return Sample(
    function, range[0] - halfBin, range[1] + halfBin, range[0], range[1], bins, components);
}

/** The colour function of a property component: grey for one channel, else RGB. */
vtkPiecewiseFunction* GreyFunction(vtkVolumeProperty* property, int component)
{
  return property->GetColorChannels(component) == 1 ? property->GetGrayTransferFunction(component)
                                                     : nullptr;
}

/** A one-component table as a three-component (grey) one. */
bcc::TransferFunctionTable GreyAsColour(const bcc::TransferFunctionTable& grey)
{
  bcc::TransferFunctionTable table;
  table.Reset(grey.Range[0], grey.Range[1], grey.Bins, 3);
  table.Clamp = grey.Clamp;
  for (int b = 0; b < table.Bins; ++b)
  {
    std::fill_n(table.Values.begin() + 3 * b, 3, grey.Values[b]);
  }
  return table;
}

double Clamp01(double v)
{
  return std::min(1.0, std::max(0.0, v));
}
}

//------------------------------------------------------------------------------
bcc::TransferFunctionTable vtkBCCTransferFunctionTable::Tabulate(
  vtkColorTransferFunction* function, double lo, double hi, int bins)
{
  return SampleOver(function, lo, hi, bins, 3);
}

//------------------------------------------------------------------------------
bcc::TransferFunctionTable vtkBCCTransferFunctionTable::Tabulate(
  vtkPiecewiseFunction* function, double lo, double hi, int bins)
{
  return SampleOver(function, lo, hi, bins, 1);
}

//------------------------------------------------------------------------------
bcc::TransferFunctionTable vtkBCCTransferFunctionTable::TabulateOverRange(
  vtkColorTransferFunction* function, int bins)
{
  return SampleOverRange(function, bins, 3);
}

//------------------------------------------------------------------------------
bcc::TransferFunctionTable vtkBCCTransferFunctionTable::TabulateOverRange(
  vtkPiecewiseFunction* function, int bins)
{
  return SampleOverRange(function, bins, 1);
}

//------------------------------------------------------------------------------
bcc::TransferFunctionTable vtkBCCTransferFunctionTable::TabulateColour(
  vtkVolumeProperty* property, int component, double lo, double hi, int bins)
{
  if (vtkPiecewiseFunction* grey = GreyFunction(property, component))
  {
    return GreyAsColour(Tabulate(grey, lo, hi, bins));
  }
  return Tabulate(property->GetRGBTransferFunction(component), lo, hi, bins);
}

//------------------------------------------------------------------------------
bcc::TransferFunctionTable vtkBCCTransferFunctionTable::TabulateColourOverRange(
  vtkVolumeProperty* property, int component, int bins)
{
  if (vtkPiecewiseFunction* grey = GreyFunction(property, component))
  {
    return GreyAsColour(SampleOverRange(grey, bins, 1));
  }
  return SampleOverRange(property->GetRGBTransferFunction(component), bins, 3);
}

//------------------------------------------------------------------------------
std::vector<float> vtkBCCTransferFunctionTable::TabulateRGBA(vtkVolumeProperty* property,
  int component, double lo, double hi, int bins, double sampleDistance)
{
  const bcc::TransferFunctionTable colour = TabulateColour(property, component, lo, hi, bins);
  const bcc::TransferFunctionTable opacity =
    Tabulate(property->GetScalarOpacity(component), lo, hi, bins);
  const double unitDistance = property->GetScalarOpacityUnitDistance(component);
  std::vector<float> rgba(4 * static_cast<std::size_t>(colour.Bins));
  for (int b = 0; b < colour.Bins; ++b)
  {
    for (int c = 0; c < 3; ++c)
    {
      rgba[4 * b + c] = static_cast<float>(Clamp01(colour.Values[3 * b + c]));
    }
    rgba[4 * b + 3] =
      static_cast<float>(bcc::CorrectOpacity(opacity.Values[b], sampleDistance, unitDistance));
  }
  return rgba;
}

//------------------------------------------------------------------------------
void vtkBCCTransferFunctionTable::TabulateColourAndExtinction(vtkVolumeProperty* property,
  int component, double lo, double hi, int bins, bcc::TransferFunctionSamples& samples)
{
  const bcc::TransferFunctionTable colour = TabulateColour(property, component, lo, hi, bins);
  const bcc::TransferFunctionTable opacity =
    Tabulate(property->GetScalarOpacity(component), lo, hi, bins);
  const double unitDistance = property->GetScalarOpacityUnitDistance(component);
  samples.Bins = colour.Bins;
  samples.Colour.resize(3 * static_cast<std::size_t>(colour.Bins));
  samples.Extinction.resize(static_cast<std::size_t>(colour.Bins));
  for (int b = 0; b < colour.Bins; ++b)
  {
    for (int c = 0; c < 3; ++c)
    {
      samples.Colour[3 * b + c] = static_cast<float>(Clamp01(colour.Values[3 * b + c]));
    }
    samples.Extinction[b] = static_cast<float>(
      bcc::ExtinctionFromOpacity(opacity.Values[b], unitDistance > 0.0 ? unitDistance : 1.0));
  }
}
