#include "vtkBCCCartesianInterpolator.h"

#include "bccProjectionPrefilter.h"
#include "bccReconstructionCartesian.h"
#include "bccSampleGrid.h"
#include "vtkObjectFactory.h"
#include "vtkBCCSMPTools.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

vtkStandardNewMacro(vtkBCCCartesianInterpolator);

//------------------------------------------------------------------------------
vtkBCCCartesianInterpolator::vtkBCCCartesianInterpolator() = default;

//------------------------------------------------------------------------------
vtkBCCCartesianInterpolator::~vtkBCCCartesianInterpolator() = default;

//------------------------------------------------------------------------------
void vtkBCCCartesianInterpolator::SetPrefilter(int prefilter)
{
  if (prefilter != INTERPOLATING && prefilter != ORTHOGONAL_PROJECTION)
  {
    vtkErrorMacro("Unknown prefilter " << prefilter
                                       << ": use INTERPOLATING (0) or ORTHOGONAL_PROJECTION (1).");
    return;
  }
  if (prefilter == this->Prefilter)
  {
    return;
  }
  this->Prefilter = prefilter;
  if (this->IsInitialized())
  {
    this->Prepare();
  }
  this->Modified();
}

//------------------------------------------------------------------------------
const char* vtkBCCCartesianInterpolator::GetPrefilterAsString()
{
  return this->Prefilter == ORTHOGONAL_PROJECTION ? "OrthogonalProjection" : "Interpolating";
}

//------------------------------------------------------------------------------
double vtkBCCCartesianInterpolator::GetSupportRadius()
{
  if (this->InterpolationMode == CUBIC_BSPLINE)
  {
    return std::numeric_limits<double>::infinity();
  }
  double h[3] = { 1.0, 1.0, 1.0 };
  if (this->IsInitialized())
  {
    std::copy(this->GetSamples().Lattice.Spacing, this->GetSamples().Lattice.Spacing + 3, h);
  }
  const double length = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  return this->InterpolationMode == CATMULL_ROM ? 2.0 * length : length;
}

//------------------------------------------------------------------------------
bool vtkBCCCartesianInterpolator::Prepare()
{
  this->Coefficients.clear();
  if (this->InterpolationMode != CUBIC_BSPLINE)
  {
    return true;
  }
  const bcc::SampleGrid& grid = this->GetSamples();
  const bcc::Extent& box = grid.Box;
  const bcc::Index n = box.NumberOfSamples();
  this->Coefficients.assign(grid.Data, grid.Data + n);
  double* data = this->Coefficients.data();
  const bcc::Index dims[3] = { box.Dimension(0), box.Dimension(1), box.Dimension(2) };
  const bcc::Index strides[3] = { 1, dims[0], dims[0] * dims[1] };
  // One pass per axis over all lines along it (tensor-product prefilter).
  for (int axis = 0; axis < 3; ++axis)
  {
    this->ReportProgress(axis / 3.0);
    const bcc::Index length = dims[axis];
    if (length < 3)
    {
      continue;
    }
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const bcc::Index lines = dims[u] * dims[v];
    if (this->Prefilter == ORTHOGONAL_PROJECTION)
    {
      const bcc::FourierTransform transform(static_cast<size_t>(2 * (length - 1)));
      vtkBCCSMPTools::For(0, lines, [&](vtkIdType begin, vtkIdType end) {
        std::vector<std::complex<double>> scratch(transform.Size() + transform.ScratchSize());
        for (vtkIdType line = begin; line < end; ++line)
        {
          const bcc::Index start = (line % dims[u]) * strides[u] + (line / dims[u]) * strides[v];
          bcc::ProjectCubicBSplineLine(
            data + start, strides[axis], length, transform, scratch.data());
        }
      });
      continue;
    }
    const std::vector<double> factors = bcc::CubicBSplineFactors(length - 2);
    vtkBCCSMPTools::For(0, lines, [&](vtkIdType begin, vtkIdType end) {
      std::vector<double> scratch(static_cast<size_t>(length));
      for (vtkIdType line = begin; line < end; ++line)
      {
        const bcc::Index start = (line % dims[u]) * strides[u] + (line / dims[u]) * strides[v];
        bcc::PrefilterCubicBSplineLine(
          data + start, strides[axis], length, factors.data(), scratch.data());
      }
    });
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkBCCCartesianInterpolator::EvaluateBSpline(
  vtkIdType n, const double* xyz, double* values, double* gradients) const
{
  const bcc::SampleGrid& grid = this->GetSamples();
  const bcc::Extent& box = grid.Box;
  const double* coefficients = this->Coefficients.data();
  const auto fetch = [coefficients, &box](bcc::Index i, bcc::Index j, bcc::Index k) {
    return bcc::PointSymmetricCoefficient(coefficients, box, i, j, k);
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (vtkIdType p = 0; p < n; ++p)
  {
    double* gradient = gradients ? gradients + 3 * p : nullptr;
    double u[3];
    bool clamped[3] = { false, false, false };
    bool outside = false, finite = true;
    for (int a = 0; a < 3; ++a)
    {
      u[a] = bcc::SnapToSample((xyz[3 * p + a] - grid.Lattice.Origin[a]) / grid.Lattice.Spacing[a]);
      const double lo = static_cast<double>(box.Lo[a]), hi = static_cast<double>(box.Hi[a]);
      if (u[a] < lo || u[a] > hi)
      {
        outside = true;
        clamped[a] = true;
        u[a] = u[a] < lo ? lo : hi;
      }
      else if (std::isnan(u[a]))
      {
        finite = false;
      }
    }
    if (!finite)
    {
      values[p] = nan;
      if (gradient)
      {
        std::fill(gradient, gradient + 3, nan);
      }
      continue;
    }
    if (outside && grid.Policy != bcc::OutOfDomain::Clamp)
    {
      const bool constant = grid.Policy == bcc::OutOfDomain::Constant;
      values[p] = constant ? grid.Constant : nan;
      if (gradient)
      {
        std::fill(gradient, gradient + 3, constant ? 0.0 : nan);
      }
      continue;
    }
    bcc::AxisTaps taps[3];
    for (int a = 0; a < 3; ++a)
    {
      bcc::CubicBSplineTaps(u[a], box.Lo[a], box.Hi[a], taps[a]);
    }
    values[p] = bcc::TensorProduct(taps, fetch, grid.Lattice.Spacing, gradient);
    if (gradient)
    {
      for (int a = 0; a < 3; ++a)
      {
        if (clamped[a])
        {
          gradient[a] = 0.0;
        }
      }
    }
  }
}

//------------------------------------------------------------------------------
void vtkBCCCartesianInterpolator::EvaluateRange(
  vtkIdType n, const double* xyz, double* values, double* gradients) const
{
  const bcc::SampleGrid& grid = this->GetSamples();
  if (this->InterpolationMode == CUBIC_BSPLINE)
  {
    if (static_cast<bcc::Index>(this->Coefficients.size()) != grid.Box.NumberOfSamples())
    {
      // The method changed to CUBIC_BSPLINE after Initialize().
      std::fill(values, values + n, std::numeric_limits<double>::quiet_NaN());
      if (gradients)
      {
        std::fill(gradients, gradients + 3 * n, std::numeric_limits<double>::quiet_NaN());
      }
      return;
    }
    this->EvaluateBSpline(n, xyz, values, gradients);
    return;
  }
  // The samples are read in their own type (no copy of the volume).
  this->DispatchSamples([&](const auto& grid) {
    const auto fetch = [&grid](bcc::Index i, bcc::Index j, bcc::Index k) {
      return grid.At(i, j, k);
    };
    const bool catmullRom = this->InterpolationMode == CATMULL_ROM;
    for (vtkIdType p = 0; p < n; ++p)
    {
      double* gradient = gradients ? gradients + 3 * p : nullptr;
      bcc::AxisTaps taps[3];
      bool finite = true;
      for (int a = 0; a < 3; ++a)
      {
        double u = bcc::SnapToSample(
          (xyz[3 * p + a] - grid.Lattice.Origin[a]) / grid.Lattice.Spacing[a]);
        if (std::isnan(u))
        {
          finite = false;
          u = static_cast<double>(grid.Box.Lo[a]);
        }
        // Three cells beyond the box every tap is outside it, so farther points
        // give the same result under every policy (and floor() stays in range).
        u = std::min(std::max(u, grid.Box.Lo[a] - 3.0), grid.Box.Hi[a] + 3.0);
        if (catmullRom)
        {
          bcc::CatmullRomTaps(u, grid.Box.Lo[a], grid.Box.Hi[a], taps[a]);
        }
        else
        {
          bcc::LinearTaps(u, grid.Box.Lo[a], grid.Box.Hi[a], taps[a]);
        }
      }
      if (!finite)
      {
        values[p] = std::numeric_limits<double>::quiet_NaN();
        if (gradient)
        {
          std::fill(gradient, gradient + 3, values[p]);
        }
        continue;
      }
      values[p] = bcc::TensorProduct(taps, fetch, grid.Lattice.Spacing, gradient);
    }
  });
}

//------------------------------------------------------------------------------
void vtkBCCCartesianInterpolator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "InterpolationMode: " << this->InterpolationMode << "\n";
  os << indent << "Prefilter: " << this->GetPrefilterAsString() << "\n";
}
