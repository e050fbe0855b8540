#include "vtkBCCPrefilteredSplineInterpolator.h"

#include "bccBoxSplinePrefilter.h"
#include "vtkBCCFilterUtilities.h"
#include "vtkFloatArray.h"

#include <cmath>
#include <cstring>
#include <limits>

struct vtkBCCPrefilteredSplineInterpolator::Internals
{
  double SampleBounds[6] = { 0, 0, 0, 0, 0, 0 };
  bool Valid = false;
};

//------------------------------------------------------------------------------
vtkBCCPrefilteredSplineInterpolator::vtkBCCPrefilteredSplineInterpolator()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkBCCPrefilteredSplineInterpolator::~vtkBCCPrefilteredSplineInterpolator() = default;

//------------------------------------------------------------------------------
bool vtkBCCPrefilteredSplineInterpolator::BeginPrepare(const char* what)
{
  this->Internal->Valid = false;
  const bcc::Extent& box = this->GetSamples().Box;
  if (what && (box.Dimension(0) < 2 || box.Dimension(1) < 2 || box.Dimension(2) < 2))
  {
    vtkErrorMacro("The " << what << " needs at least 2 samples along each axis, the volume has "
                         << box.Dimension(0) << " x " << box.Dimension(1) << " x "
                         << box.Dimension(2) << ".");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkBCCPrefilteredSplineInterpolator::HasFiniteSamples() const
{
  bool finite = true;
  this->DispatchSamples(
    [&finite](const auto& grid)
    {
      const bcc::Index n = grid.Box.NumberOfSamples();
      for (bcc::Index id = 0; id < n && finite; ++id)
      {
        finite = std::isfinite(static_cast<double>(grid.Data[id]));
      }
    });
  return finite;
}

//------------------------------------------------------------------------------
void vtkBCCPrefilteredSplineInterpolator::EndPrepare()
{
  const bcc::SampleGrid& grid = this->GetSamples();
  grid.Box.Bounds(grid.Lattice, this->Internal->SampleBounds);
  this->Internal->Valid = true;
}

//------------------------------------------------------------------------------
bcc::Extent vtkBCCPrefilteredSplineInterpolator::PaddedBox(
  const bcc::Extent& box, const bcc::Index padding[3])
{
  bcc::Extent padded = box;
  for (int a = 0; a < 3; ++a)
  {
    padded.Lo[a] -= padding[a];
    padded.Hi[a] += padding[a];
  }
  return padded;
}

//------------------------------------------------------------------------------
void vtkBCCPrefilteredSplineInterpolator::StoreMirroredCoefficients(const bcc::Extent& box,
  const bcc::Index padding[3], std::vector<float>& storage, bcc::SampleGridOf<float>& grid)
{
  const bcc::Extent padded = PaddedBox(box, padding);
  storage.resize(static_cast<size_t>(padded.NumberOfSamples()));
  // Rows from the last to the first: a row's padded offset is at least its
  // offset in `box`, so no row is overwritten before it moves.
  const bcc::Index nx = box.Dimension(0);
  for (bcc::Index k = box.Hi[2]; k >= box.Lo[2]; --k)
  {
    for (bcc::Index j = box.Hi[1]; j >= box.Lo[1]; --j)
    {
      float* row = storage.data() + box.PointId(box.Lo[0], j, k);
      std::memmove(storage.data() + padded.PointId(box.Lo[0], j, k), row,
        static_cast<size_t>(nx) * sizeof(float));
    }
  }
  // The padding reads only sites of `box`, which it does not write.
  vtkBCCSMPTools::For(0, static_cast<vtkIdType>(padded.NumberOfSamples()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType id = begin; id < end; ++id)
      {
        const auto ijk = padded.PointIndex(static_cast<bcc::Index>(id));
        if (!box.ContainsIndex(ijk[0], ijk[1], ijk[2]))
        {
          storage[static_cast<size_t>(id)] = storage[static_cast<size_t>(
            padded.PointId(bcc::MirrorIntoBox(box, bcc::IndexToLattice(ijk[0], ijk[1], ijk[2]))))];
        }
      }
    });
  grid = this->GetSamples().Retyped(storage.data());
  grid.Box = padded;
  grid.Policy = bcc::OutOfDomain::Clamp;
}

//------------------------------------------------------------------------------
bool vtkBCCPrefilteredSplineInterpolator::GetCoefficientsValid() const
{
  return this->Internal->Valid;
}

//------------------------------------------------------------------------------
bool vtkBCCPrefilteredSplineInterpolator::GetCoefficients(
  const int extent[6], vtkFloatArray* coefficients)
{
  if (!coefficients)
  {
    vtkErrorMacro("GetCoefficients needs an output array.");
    return false;
  }
  if (!this->IsInitialized() || !this->Internal->Valid)
  {
    vtkErrorMacro("GetCoefficients needs a successful Initialize().");
    return false;
  }
  bcc::Extent box;
  for (int a = 0; a < 3; ++a)
  {
    box.Lo[a] = extent[2 * a];
    box.Hi[a] = extent[2 * a + 1];
  }
  coefficients->SetNumberOfComponents(1);
  coefficients->SetNumberOfTuples(static_cast<vtkIdType>(box.NumberOfSamples()));
  float* out = coefficients->GetPointer(0);
  vtkBCCSMPTools::For(0, static_cast<vtkIdType>(box.NumberOfSamples()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType id = begin; id < end; ++id)
      {
        const auto ijk = box.PointIndex(static_cast<bcc::Index>(id));
        out[id] =
          static_cast<float>(this->CoefficientAt(bcc::IndexToLattice(ijk[0], ijk[1], ijk[2])));
      }
    });
  coefficients->Modified();
  return true;
}

//------------------------------------------------------------------------------
double vtkBCCPrefilteredSplineInterpolator::GetSupportRadius()
{
  return this->GetUsesGlobalPrefilter() ? std::numeric_limits<double>::infinity()
                                        : this->GetLocalSupportRadius();
}

//------------------------------------------------------------------------------
void vtkBCCPrefilteredSplineInterpolator::EvaluateRange(
  vtkIdType n, const double* xyz, double* values, double* gradients) const
{
  const Internals& internal = *this->Internal;
  if (!internal.Valid)
  {
    // The last change of a setting failed (Prepare() reported why).
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::fill(values, values + n, nan);
    if (gradients)
    {
      std::fill(gradients, gradients + 3 * n, nan);
    }
    return;
  }
  const bcc::SampleGrid& grid = this->GetSamples();
  const bool global = this->GetUsesGlobalPrefilter();
  const double scale[3] = { 2.0 / grid.Lattice.Spacing[0], 2.0 / grid.Lattice.Spacing[1],
    1.0 / grid.Lattice.Spacing[2] };
  for (vtkIdType p = 0; p < n; ++p)
  {
    double x[3] = { xyz[3 * p], xyz[3 * p + 1], xyz[3 * p + 2] };
    bool clamped[3] = { false, false, false };
    double* g = gradients ? gradients + 3 * p : nullptr;
    // Beyond the sample bounds the out-of-domain policy decides (class doc).
    if (global && bcc::ApplyOutOfDomainPolicy(x, internal.SampleBounds, grid, clamped, values[p], g))
    {
      continue;
    }
    double L[3];
    grid.Lattice.PositionToLattice(x, L);
    values[p] = this->EvaluateLattice(L, g);
    if (g)
    {
      for (int a = 0; a < 3; ++a)
      {
        g[a] = clamped[a] ? 0.0 : g[a] * scale[a];
      }
    }
  }
}

//------------------------------------------------------------------------------
void vtkBCCPrefilteredSplineInterpolator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CoefficientsValid: " << (this->Internal->Valid ? "yes" : "no") << "\n";
}
