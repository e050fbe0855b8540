// vtkBCCTransferFunctionTable and bcc::TransferFunctionTable: the bin-centre
// convention against VTK's own tables (vtkColorTransferFunction::GetTable,
// vtkPiecewiseFunction::GetTable and the functions' pointwise values),
// exactness of the lookup for linear functions, clamping, grey colour,
// opacity correction and extinction.
#include "BCCTestUtilities.h"

#include "bccPreIntegration.h"
#include "vtkBCCTransferFunctionTable.h"
#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <vector>

namespace
{
constexpr double Tight = 1e-12;

/** The stock table of n points over [x0, x1] (end points included). */
std::vector<double> StockTable(vtkColorTransferFunction* f, double x0, double x1, int n)
{
  std::vector<double> table(3 * static_cast<std::size_t>(n));
  f->GetTable(x0, x1, n, table.data());
  return table;
}

void TestBinCentresAreTheStockSamples()
{
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(-2.0, 0.1, 0.2, 0.9);
  colour->AddRGBPoint(0.5, 0.8, 0.1, 0.3);
  colour->AddRGBPoint(3.0, 1.0, 0.9, 0.2);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(-2.0, 0.0);
  opacity->AddPoint(0.0, 0.7);
  opacity->AddPoint(3.0, 0.2);
  for (int bins : { 1, 2, 7, 256, 4096 })
  {
    const double lo = -1.0, hi = 2.5;
    using Table = vtkBCCTransferFunctionTable;
    const bcc::TransferFunctionTable c = Table::Tabulate(colour, lo, hi, bins);
    const bcc::TransferFunctionTable a = Table::Tabulate(opacity, lo, hi, bins);
    BCC_CHECK(c.Bins == bins && c.Components == 3 && a.Components == 1);
    BCC_CHECK(static_cast<int>(c.Values.size()) == 3 * bins);
    // Bin b holds the function at lo + (b + 1/2) w, pointwise.
    double worst = 0.0;
    for (int b = 0; b < bins; ++b)
    {
      const double x = lo + (b + 0.5) * (hi - lo) / bins;
      BCC_CHECK(std::abs(c.BinScalar(b) - x) < Tight);
      double rgb[3];
      colour->GetColor(x, rgb);
      for (int k = 0; k < 3; ++k)
      {
        worst = std::max(worst, std::abs(c.Values[3 * b + k] - rgb[k]));
      }
      worst = std::max(worst, std::abs(a.Values[b] - opacity->GetValue(x)));
      // A lookup at a bin centre is the bin's value.
      double out[3];
      c.Lookup(x, out);
      for (int k = 0; k < 3; ++k)
      {
        worst = std::max(worst, std::abs(out[k] - c.Values[3 * b + k]));
      }
    }
    BCC_CHECK(worst < Tight);
    // The same samples are the stock table over [lo + w/2, hi - w/2].
    const double w = (hi - lo) / bins;
    const std::vector<double> stock = StockTable(colour, lo + 0.5 * w, hi - 0.5 * w, bins);
    double stockDifference = 0.0;
    for (std::size_t i = 0; i < stock.size(); ++i)
    {
      stockDifference = std::max(stockDifference, std::abs(stock[i] - c.Values[i]));
    }
    BCC_CHECK(stockDifference < Tight);
  }
}

void TestLinearFunctionsAreExactBetweenCentres()
{
  // A linear function is reproduced exactly between the first and last bin
  // centres, and constant (its value at the outer centre) beyond them.
  vtkNew<vtkPiecewiseFunction> ramp;
  ramp->AddPoint(0.0, 0.0);
  ramp->AddPoint(4.0, 1.0);
  const int bins = 16;
  const bcc::TransferFunctionTable t = vtkBCCTransferFunctionTable::Tabulate(ramp, 0.0, 4.0, bins);
  const double w = 4.0 / bins;
  double worst = 0.0;
  for (int i = 0; i <= 1000; ++i)
  {
    const double x = 0.5 * w + (4.0 - w) * i / 1000.0;
    double v;
    t.Lookup(x, &v);
    worst = std::max(worst, std::abs(v - x / 4.0));
  }
  BCC_CHECK(worst < Tight);
  double v;
  t.Lookup(0.1 * w, &v);
  BCC_CHECK(std::abs(v - t.Values[0]) < Tight);
  t.Lookup(4.0, &v);
  BCC_CHECK(std::abs(v - t.Values[bins - 1]) < Tight);
  // Against the stock end-point table the difference is at most half a bin
  // of the function's slope.
  std::vector<double> stock(bins);
  ramp->GetTable(0.0, 4.0, bins, stock.data());
  double offset = 0.0;
  for (int b = 0; b < bins; ++b)
  {
    offset = std::max(offset, std::abs(stock[b] - t.Values[b]));
  }
  BCC_CHECK(offset <= 0.5 * w / 4.0 + Tight);
  BCC_CHECK(offset > 0.0);
}

void TestClampingAndEmptyFunctions()
{
  vtkNew<vtkPiecewiseFunction> f;
  f->AddPoint(1.0, 0.3);
  f->AddPoint(2.0, 0.6);
  bcc::TransferFunctionTable t = vtkBCCTransferFunctionTable::TabulateOverRange(f, 64);
  // Placed on the node range: the end centres on the end nodes, the samples
  // those of the stock table over the range.
  BCC_CHECK(std::abs(t.BinScalar(0) - 1.0) < Tight && std::abs(t.BinScalar(63) - 2.0) < Tight);
  BCC_CHECK(t.Clamp);
  std::vector<double> stock(64);
  f->GetTable(1.0, 2.0, 64, stock.data());
  BCC_CHECK(stock == t.Values);
  double v;
  t.Lookup(-5.0, &v);
  BCC_CHECK(std::abs(v - t.Values[0]) < Tight);
  t.Lookup(9.0, &v);
  BCC_CHECK(std::abs(v - t.Values[63]) < Tight);
  t.Lookup(std::nan(""), &v);
  BCC_CHECK(v == 0.0);
  f->ClampingOff();
  t = vtkBCCTransferFunctionTable::TabulateOverRange(f, 64);
  BCC_CHECK(!t.Clamp);
  t.Lookup(0.5, &v);
  BCC_CHECK(v == 0.0);
  t.Lookup(2.5, &v);
  BCC_CHECK(v == 0.0);
  t.Lookup(1.5, &v);
  BCC_CHECK(std::abs(v - 0.45) < Tight);
  // Zero exactly beyond the end nodes, the function's own values on them.
  t.Lookup(1.0, &v);
  BCC_CHECK(std::abs(v - f->GetValue(1.0)) < Tight);
  t.Lookup(2.0, &v);
  BCC_CHECK(std::abs(v - f->GetValue(2.0)) < Tight);
  t.Lookup(std::nextafter(1.0, 0.0), &v);
  BCC_CHECK(v == 0.0);
  t.Lookup(std::nextafter(2.0, 3.0), &v);
  BCC_CHECK(v == 0.0);

  vtkNew<vtkPiecewiseFunction> empty;
  t = vtkBCCTransferFunctionTable::TabulateOverRange(empty, 32);
  t.Lookup(0.0, &v);
  BCC_CHECK(v == 0.0 && t.Bins == 32);
  t = vtkBCCTransferFunctionTable::Tabulate(static_cast<vtkPiecewiseFunction*>(nullptr), 0, 1, 8);
  BCC_CHECK(t.Bins == 8 && t.Values == std::vector<double>(8, 0.0));
  t = vtkBCCTransferFunctionTable::Tabulate(f.Get(), 0, 1, 0);
  t.Lookup(0.5, &v);
  BCC_CHECK(t.Bins == 0 && v == 0.0);
}

void TestPropertyTables()
{
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkPiecewiseFunction> grey;
  grey->AddPoint(0.0, 0.2);
  grey->AddPoint(10.0, 0.8);
  property->SetColor(grey);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(10.0, 1.0);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(2.0);
  const int bins = 10;

  // One colour channel: the grey function in all three components, and the
  // property keeps its one channel.
  const bcc::TransferFunctionTable colour =
    vtkBCCTransferFunctionTable::TabulateColour(property, 0, 0.0, 10.0, bins);
  BCC_CHECK(property->GetColorChannels(0) == 1);
  for (int b = 0; b < bins; ++b)
  {
    const double g = grey->GetValue(b + 0.5);
    for (int k = 0; k < 3; ++k)
    {
      BCC_CHECK(std::abs(colour.Values[3 * b + k] - g) < Tight);
    }
  }
  const bcc::TransferFunctionTable overRange =
    vtkBCCTransferFunctionTable::TabulateColourOverRange(property, 0, bins);
  BCC_CHECK(std::abs(overRange.BinScalar(0)) < Tight);
  BCC_CHECK(std::abs(overRange.BinScalar(bins - 1) - 10.0) < Tight);
  BCC_CHECK(std::abs(overRange.Values[3 * (bins - 1)] - 0.8) < Tight);

  // RGBA with the opacity corrected to a sample distance of 0.5 (Max 1995).
  const std::vector<float> rgba =
    vtkBCCTransferFunctionTable::TabulateRGBA(property, 0, 0.0, 10.0, bins, 0.5);
  const std::vector<float> plain =
    vtkBCCTransferFunctionTable::TabulateRGBA(property, 0, 0.0, 10.0, bins, 0.0);
  BCC_CHECK(rgba.size() == 4u * bins);
  for (int b = 0; b < bins; ++b)
  {
    const double alpha = (b + 0.5) / 10.0;
    BCC_CHECK(std::abs(plain[4 * b + 3] - alpha) < 1e-6);
    BCC_CHECK(std::abs(rgba[4 * b + 3] - (1.0 - std::pow(1.0 - alpha, 0.25))) < 1e-6);
    BCC_CHECK(std::abs(rgba[4 * b] - grey->GetValue(b + 0.5)) < 1e-6);
  }

  // Colour and extinction: tau = -ln(1 - alpha) / d_ref at the same centres.
  bcc::TransferFunctionSamples samples;
  vtkBCCTransferFunctionTable::TabulateColourAndExtinction(property, 0, 0.0, 10.0, bins, samples);
  BCC_CHECK(samples.Bins == bins && samples.Extinction.size() == static_cast<std::size_t>(bins));
  for (int b = 0; b < bins; ++b)
  {
    const double alpha = (b + 0.5) / 10.0;
    BCC_CHECK(std::abs(samples.Extinction[b] + std::log(1.0 - alpha) / 2.0) < 1e-5);
    // The table's centres are the pre-integration bins' centres.
    BCC_CHECK(std::abs(bcc::BinCentre(b, bins) * 10.0 - colour.BinScalar(b)) < Tight);
  }
}

void TestOpacityCorrection()
{
  BCC_CHECK(bcc::CorrectOpacity(0.3, 1.0, 1.0) == 0.3);
  BCC_CHECK(bcc::CorrectOpacity(0.3, 0.0, 1.0) == 0.3);
  BCC_CHECK(bcc::CorrectOpacity(0.3, 1.0, 0.0) == 0.3);
  BCC_CHECK(bcc::CorrectOpacity(1.5, 0.5, 1.0) == 1.0);
  BCC_CHECK(bcc::CorrectOpacity(-0.5, 0.5, 1.0) == 0.0);
  // Two half steps compose to one full step.
  const double half = bcc::CorrectOpacity(0.6, 0.5, 1.0);
  BCC_CHECK(std::abs(1.0 - (1.0 - half) * (1.0 - half) - 0.6) < Tight);
}
}

int main()
{
  TestBinCentresAreTheStockSamples();
  TestLinearFunctionsAreExactBetweenCentres();
  TestClampingAndEmptyFunctions();
  TestPropertyTables();
  TestOpacityCorrection();
  return bcctest::Finish("TestBCCTransferFunctionTable");
}
