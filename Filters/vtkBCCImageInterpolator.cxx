#include "vtkBCCImageInterpolator.h"

#include "bccReconstructionSheared.h"
#include "bccReconstructionThesis.h"
#include "bccSampleGrid.h"
#include "vtkObjectFactory.h"

#include <type_traits>

struct vtkBCCImageInterpolator::Internals
{
  bcc::ShearedCells Cells;                       // SHEARED_TRILINEAR, from the view
  bcc::AlternatingShearedTrilinearSetup Storage; // ALTERNATING_SHEARED_TRILINEAR, per volume
};

vtkStandardNewMacro(vtkBCCImageInterpolator);

namespace
{
using bcc::thesis::SiteReader;

/** Values (and gradients when not null) of a thesis kernel at n points. */
template <class Kernel, class Reader>
void EvaluateKernel(const Kernel& kernel, const Reader& reader, vtkIdType n, const double* xyz,
  double* values, double* gradients)
{
  for (vtkIdType id = 0; id < n; ++id)
  {
    values[id] = kernel.Evaluate(reader, xyz + 3 * id, gradients ? gradients + 3 * id : nullptr);
  }
}

/** EvaluateKernel, through the kernel's batched evaluation when no gradient is asked for. */
template <class Kernel, class Reader>
void EvaluateKernelBatched(const Kernel& kernel, const Reader& reader, vtkIdType n,
  const double* xyz, double* values, double* gradients)
{
  if (!gradients)
  {
    kernel.EvaluateMany(reader, n, xyz, values);
    return;
  }
  EvaluateKernel(kernel, reader, n, xyz, values, gradients);
}

template <class Kernel>
Kernel MakePlaneKernel(int axis)
{
  Kernel kernel;
  kernel.Axis = axis;
  return kernel;
}

bcc::thesis::SimplifiedTrilinearKernel MakeSimplifiedKernel(int axis, const int* shear)
{
  bcc::thesis::SimplifiedTrilinearKernel kernel;
  kernel.Axis = axis;
  kernel.Shear[0] = shear[0];
  kernel.Shear[1] = shear[1];
  return kernel;
}

template <class Grid>
bcc::thesis::TrilinearKernel MakeTrilinearKernel(int mode, const Grid& samples)
{
  bcc::thesis::TrilinearKernel kernel;
  kernel.SetCornerSamples(mode == vtkBCCImageInterpolator::TRILINEAR_2 ? 2 : 6);
  kernel.SetInverseDistanceWeights(samples.Lattice);
  return kernel;
}

/** Thesis 3.5: sheared trilinear in lattice coordinates, gradient to world units. */
template <class Grid>
void EvaluateSheared(const Grid& grid, const bcc::ShearedCells& cells, vtkIdType n,
  const double* xyz, double* values, double* gradients)
{
  const double scale[3] = { 2.0 / grid.Lattice.Spacing[0], 2.0 / grid.Lattice.Spacing[1],
    1.0 / grid.Lattice.Spacing[2] };
  for (vtkIdType p = 0; p < n; ++p)
  {
    double L[3];
    grid.Lattice.PositionToLattice(xyz + 3 * p, L);
    if (gradients)
    {
      double* g = gradients + 3 * p;
      values[p] = bcc::ShearedTrilinear(grid, cells, L, g);
      g[0] *= scale[0];
      g[1] *= scale[1];
      g[2] *= scale[2];
    }
    else
    {
      values[p] = bcc::ShearedTrilinear(grid, cells, L, nullptr);
    }
  }
}

/** Thesis 3.6: one trilinear interpolation in index space. */
template <class Grid>
void EvaluateAlternating(const Grid& grid,
  const bcc::AlternatingShearedTrilinearSetup& setup, vtkIdType n, const double* xyz,
  double* values, double* gradients)
{
  if (gradients)
  {
    for (vtkIdType p = 0; p < n; ++p)
    {
      values[p] = bcc::AlternatingShearedTrilinear(grid, setup, xyz + 3 * p, gradients + 3 * p);
    }
  }
  else
  {
    for (vtkIdType p = 0; p < n; ++p)
    {
      values[p] = bcc::AlternatingShearedTrilinear(grid, setup, xyz + 3 * p, nullptr);
    }
  }
}
}

//------------------------------------------------------------------------------
vtkBCCImageInterpolator::vtkBCCImageInterpolator()
  : InterpolationMode(BARYCENTRIC)
  , PlaneStackAxis(2)
  , ShearDirections{ 1, 1 }
  , Internal(new Internals)
{
  this->ViewDirectionChanged();
}

//------------------------------------------------------------------------------
vtkBCCImageInterpolator::~vtkBCCImageInterpolator() = default;

//------------------------------------------------------------------------------
void vtkBCCImageInterpolator::SetInterpolationMode(int mode)
{
  if (mode < 0 || mode >= NUMBER_OF_INTERPOLATION_MODES)
  {
    vtkErrorMacro("InterpolationMode must be 0 to " << NUMBER_OF_INTERPOLATION_MODES - 1
                                                    << ", got " << mode << ".");
    return;
  }
  if (mode != this->InterpolationMode)
  {
    this->InterpolationMode = mode;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkBCCImageInterpolator::ViewDirectionChanged()
{
  // One choice for every view-dependent mode: the plane stack most
  // perpendicular to the view and the shear directions along it.
  const bcc::ShearedCells cells = bcc::ShearedCells::ForViewDirection(this->ViewDirection);
  this->Internal->Cells = cells;
  this->PlaneStackAxis = cells.Axis;
  this->ShearDirections[0] = cells.ShearU[0];
  this->ShearDirections[1] = cells.ShearV[0];
}

//------------------------------------------------------------------------------
bool vtkBCCImageInterpolator::Prepare()
{
  this->Internal->Storage.Set(this->GetSamples());
  return true;
}

//------------------------------------------------------------------------------
bool vtkBCCImageInterpolator::GetIsViewDependent()
{
  switch (this->InterpolationMode)
  {
    case BILINEAR:
    case SIMPLIFIED_TRILINEAR:
    case BILINEAR_SPATIAL:
    case SHEARED_TRILINEAR:
      return true;
    default:
      return false;
  }
}

//------------------------------------------------------------------------------
bool vtkBCCImageInterpolator::GetHasLinearPrecision()
{
  switch (this->InterpolationMode)
  {
    case NEAREST:
    case BILINEAR:
    case SIMPLIFIED_TRILINEAR:
      return false;
    default:
      return true;
  }
}

//------------------------------------------------------------------------------
double vtkBCCImageInterpolator::GetSupportRadius()
{
  namespace thesis = bcc::thesis;
  const SiteReader reader(this->GetSamples());
  const int axis = this->PlaneStackAxis;
  const bcc::Geometry geometry =
    this->IsInitialized() ? this->GetSamples().Lattice : bcc::Geometry();
  switch (this->InterpolationMode)
  {
    case NEAREST:
      return thesis::NearestKernel::SupportRadius(reader);
    case BILINEAR:
      return MakePlaneKernel<thesis::BilinearKernel>(axis).SupportRadius(reader);
    case SIMPLIFIED_TRILINEAR:
      return MakeSimplifiedKernel(axis, this->ShearDirections).SupportRadius(reader);
    case BILINEAR_SPATIAL:
      return MakePlaneKernel<thesis::BilinearSpatialKernel>(axis).SupportRadius(reader);
    case BARYCENTRIC:
      return thesis::BarycentricKernel::SupportRadius(reader);
    case TRILINEAR_2:
    case TRILINEAR_6:
      return MakeTrilinearKernel(this->InterpolationMode, this->GetSamples())
        .SupportRadius(reader);
    case SHEARED_TRILINEAR:
      return bcc::ShearedCellDiameter(geometry, this->Internal->Cells);
    default: // ALTERNATING_SHEARED_TRILINEAR
      return bcc::ShearedCellDiameter(geometry, bcc::ShearedCells::StorageOrder());
  }
}

//------------------------------------------------------------------------------
void vtkBCCImageInterpolator::EvaluateRange(
  vtkIdType n, const double* xyz, double* values, double* gradients) const
{
  namespace thesis = bcc::thesis;
  // The samples are read in their own type (no copy of the volume).
  this->DispatchSamples([&](const auto& grid) {
    if (this->InterpolationMode == SHEARED_TRILINEAR)
    {
      EvaluateSheared(grid, this->Internal->Cells, n, xyz, values, gradients);
      return;
    }
    if (this->InterpolationMode == ALTERNATING_SHEARED_TRILINEAR)
    {
      EvaluateAlternating(grid, this->Internal->Storage, n, xyz, values, gradients);
      return;
    }
    const bcc::thesis::SiteReaderOf<typename std::decay<decltype(grid)>::type::ValueType> reader(
      grid);
    const int axis = this->PlaneStackAxis;
    switch (this->InterpolationMode)
    {
      case NEAREST:
        EvaluateKernelBatched(thesis::NearestKernel{}, reader, n, xyz, values, gradients);
        break;
      case BILINEAR:
        EvaluateKernel(
          MakePlaneKernel<thesis::BilinearKernel>(axis), reader, n, xyz, values, gradients);
        break;
      case SIMPLIFIED_TRILINEAR:
        EvaluateKernel(
          MakeSimplifiedKernel(axis, this->ShearDirections), reader, n, xyz, values, gradients);
        break;
      case BILINEAR_SPATIAL:
        EvaluateKernel(
          MakePlaneKernel<thesis::BilinearSpatialKernel>(axis), reader, n, xyz, values, gradients);
        break;
      case BARYCENTRIC:
        EvaluateKernelBatched(thesis::BarycentricKernel{}, reader, n, xyz, values, gradients);
        break;
      default: // TRILINEAR_2, TRILINEAR_6
        EvaluateKernel(MakeTrilinearKernel(this->InterpolationMode, grid), reader, n, xyz, values,
          gradients);
        break;
    }
  });
}

//------------------------------------------------------------------------------
void vtkBCCImageInterpolator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "InterpolationMode: " << this->InterpolationMode << "\n";
  os << indent << "PlaneStackAxis: " << this->PlaneStackAxis << "\n";
  os << indent << "ShearDirections: (" << this->ShearDirections[0] << ", "
     << this->ShearDirections[1] << ")\n";
  os << indent << "SupportRadius: " << this->GetSupportRadius() << "\n";
}
