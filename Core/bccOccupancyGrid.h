/**
 * @file bccOccupancyGrid.h
 * @brief VTK-free occupancy grid for empty-space skipping on BCC and Cartesian volumes.
 *
 * The volume's storage (index grid nx x ny x nz, VTK point order; on a BCC
 * volume the thesis's eq. 1.9 storage, odd planes shifted by half a sample in
 * x and y, bccLattice.h) is cut into bricks of BrickSize^3 samples. A brick
 * covers the continuous index region [b B, (b + 1) B) per axis, where the
 * continuous index u of a point is its Cartesian reading of the storage
 * (u = (x - origin) / spacing; the site (i, j, k) of a BCC volume lies at
 * u = (i + p/2, j + p/2, k), p the parity of plane k). The first and last
 * brick of an axis extend to -inf / +inf (points outside the samples' box
 * belong to the nearest brick: the reconstructions clamp their fetches).
 *
 * Per brick the grid keeps the minimum and maximum over every site whose
 * reconstruction kernel reaches into the brick: the sites within the
 * kernel's reach (a box half-width per axis, KernelReach()) of the brick's
 * region, closed; on BCC, for the brick layers whose reach crosses the
 * first or last plane, also the sites of that plane within half a sample
 * more in x and y (the reconstructions clamp a site beyond it to the texel
 * of the same storage index there, whose parity differs). Every scheme here weights its sites (or its coefficients,
 * which the GPU mappers upload in place of the samples for the quintic box
 * spline and the two-lattice B-spline) with non-negative weights that sum to
 * one (a convex combination), so every value reconstructed inside a brick
 * lies in [Min, Max]. A brick with a NaN among its sites is never empty.
 *
 * Classification: a brick is empty when a caller's test on [Min, Max] says
 * so; for composite and additive blending (and as the building block of the
 * others) the test is "the maximum scalar opacity over the interval is 0"
 * (ZeroOpacityRanges). A vtkPiecewiseFunction is monotone between consecutive
 * nodes (linear, or the midpoint/sharpness curve, which stays between the two
 * node values), so its maximum over [a, b] is the largest of f(a), f(b) and
 * the node values inside (a, b): the test is exact, and conservative for any
 * function monotone between its nodes. Reclassifying costs O(bricks log nodes);
 * building costs O(samples (1 + 2 reach / B)).
 */
#ifndef bccOccupancyGrid_h
#define bccOccupancyGrid_h

#include "bccLattice.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace bcc
{

/** The reconstruction kernels whose reach the occupancy grid knows. */
enum class OccupancyKernel
{
  Nearest,        ///< BCC nearest site (Voronoi cell, truncated octahedron)
  Sheared,        ///< BCC (alternating) sheared trilinear (thesis 3.6 / 4.5)
  Barycentric,    ///< BCC linear box spline on the Delaunay tetrahedra
  Trilinear2,     ///< BCC linear DC-spline, trilinear-2 / trilinear-6
  CosineBSpline,  ///< trilinear B-splines on both sub-lattices
  QuinticBoxSpline,     ///< quintic box spline on its coefficients
  TwoLatticeBSpline,    ///< tricubic B-splines on both sub-lattices, on their coefficients
  CartesianNearest,     ///< Cartesian nearest sample
  CartesianTrilinear,   ///< Cartesian trilinear
  CartesianCubicBSpline ///< Cartesian tricubic (B-spline coefficients or Catmull-Rom samples)
};

/** True for the kernels of BCC volumes (their reach is in doubled lattice units). */
inline bool IsBCCKernel(OccupancyKernel kernel)
{
  return kernel != OccupancyKernel::CartesianNearest &&
    kernel != OccupancyKernel::CartesianTrilinear &&
    kernel != OccupancyKernel::CartesianCubicBSpline;
}

/**
 * Half-width of a box that holds the kernel's support around any point, in
 * doubled lattice units (bccLattice.h: X = 2i + p, Z = k) for the BCC kernels
 * and in samples for the Cartesian ones: the sites that can have a non-zero
 * weight at a point lie within this distance of it along every axis.
 * Nearest: the Voronoi cell's square faces at 1. Barycentric: a Delaunay
 * tetrahedron spans 2 (its primary edge). Sheared: the sheared cell spans
 * 2 + 1 in the plane (ShearedCellDiameter). Trilinear-2 and the cosine
 * B-spline: the sub-lattice cube of edge 2. Quintic box spline: |X_a| + |X_b|
 * < 4 (QuinticBoxSplineSupport). Two-lattice: the tricubic B-spline spans two
 * sub-lattice cells of edge 2 either side. Cartesian: 1/2, 1 and 2 samples.
 */
inline double KernelReach(OccupancyKernel kernel)
{
  switch (kernel)
  {
    case OccupancyKernel::Nearest:
      return 1.0;
    case OccupancyKernel::Sheared:
      return 3.0;
    case OccupancyKernel::Barycentric:
    case OccupancyKernel::Trilinear2:
    case OccupancyKernel::CosineBSpline:
      return 2.0;
    case OccupancyKernel::QuinticBoxSpline:
    case OccupancyKernel::TwoLatticeBSpline:
      return 4.0;
    case OccupancyKernel::CartesianNearest:
      return 0.5;
    case OccupancyKernel::CartesianTrilinear:
      return 1.0;
    case OccupancyKernel::CartesianCubicBSpline:
      return 2.0;
  }
  return 4.0;
}

/**
 * The kernel's reach per axis in continuous storage indices u (the grid's
 * unit): doubled lattice units / (2, 2, 1) on BCC, samples on Cartesian data.
 */
inline std::array<double, 3> KernelIndexReach(OccupancyKernel kernel)
{
  const double r = KernelReach(kernel);
  if (IsBCCKernel(kernel))
  {
    return { 0.5 * r, 0.5 * r, r };
  }
  return { r, r, r };
}

/**
 * Exact "is the opacity zero over [a, b]" for a transfer function that is
 * monotone between consecutive nodes (a vtkPiecewiseFunction), given its
 * nodes (sorted by x), an evaluator of the function and the range its GPU
 * table covers: values outside [RangeLo, RangeHi] read the table's end values
 * (clamp to edge), so the interval is clamped to the range first.
 */
class ZeroOpacityRanges
{
public:
  ZeroOpacityRanges() = default;

  /**
   * `x`, `y`: the nodes (x ascending); `value`: the function; [lo, hi]: the
   * range of its table (lo <= hi).
   */
  ZeroOpacityRanges(std::vector<double> x, const std::vector<double>& y,
    std::function<double(double)> value, double lo, double hi)
    : X(std::move(x))
    , Value(std::move(value))
    , RangeLo(lo)
    , RangeHi(hi)
  {
    this->NonZeroBefore.assign(this->X.size() + 1, 0);
    for (std::size_t n = 0; n < this->X.size(); ++n)
    {
      this->NonZeroBefore[n + 1] = this->NonZeroBefore[n] + (n < y.size() && y[n] != 0.0 ? 1 : 0);
    }
  }

  /** True when the function is 0 everywhere on [a, b] (false for NaN bounds or no function). */
  bool IsZeroOver(double a, double b) const
  {
    if (!this->Value || !(a <= b))
    {
      return false;
    }
    a = std::min(std::max(a, this->RangeLo), this->RangeHi);
    b = std::min(std::max(b, this->RangeLo), this->RangeHi);
    if (this->Value(a) != 0.0 || this->Value(b) != 0.0)
    {
      return false;
    }
    // Nodes strictly inside (a, b).
    const auto first = std::upper_bound(this->X.begin(), this->X.end(), a) - this->X.begin();
    const auto last = std::lower_bound(this->X.begin(), this->X.end(), b) - this->X.begin();
    return last <= first || this->NonZeroBefore[last] == this->NonZeroBefore[first];
  }

private:
  std::vector<double> X;
  std::vector<int> NonZeroBefore; // nodes with y != 0 among the first n
  std::function<double(double)> Value;
  double RangeLo = 0.0, RangeHi = 0.0;
};

/** The occupancy grid of one volume (file doc). */
class OccupancyGrid
{
public:
  /** Samples per brick edge (default 8). */
  int BrickSize = 8;

  /**
   * The smallest brick edge among smallest, 2 smallest, 4 smallest, ... (at most 64) whose
   * grid over `dims` samples has at most `maximumBricks` bricks.
   */
  static int BrickSizeWithin(const int dims[3], int smallest, double maximumBricks)
  {
    int size = std::max(1, smallest);
    auto bricks = [&](int edge) {
      double count = 1.0;
      for (int a = 0; a < 3; ++a)
      {
        count *= std::ceil(dims[a] / static_cast<double>(edge));
      }
      return count;
    };
    while (size < 64 && bricks(size) > maximumBricks)
    {
      size *= 2;
    }
    return size;
  }

  /** Index-grid dimensions the grid was built for, and bricks per axis (ceil(n / BrickSize)). */
  std::array<Index, 3> Samples{ { 0, 0, 0 } };
  std::array<Index, 3> Bricks{ { 0, 0, 0 } };

  /** Per brick (x fastest): min and max over the sites in reach (NaN ignored), a NaN among them. */
  std::vector<double> Min, Max;
  std::vector<unsigned char> HasNaN;

  /** Per brick: 1 where the brick may be visible, 0 where the last Classify() found it empty. */
  std::vector<unsigned char> Occupied;

  Index NumberOfBricks() const { return this->Bricks[0] * this->Bricks[1] * this->Bricks[2]; }
  Index BrickIndex(Index bx, Index by, Index bz) const
  {
    return bx + this->Bricks[0] * (by + this->Bricks[1] * bz);
  }

  /**
   * Per axis, how far (storage indices) Build() moves the window of sites in reach of a brick
   * towards higher indices: brick b takes the sites within [b B - reach + offset, (b + 1) B +
   * reach + offset] (default 0: centred). With reach r + (l + h) / 2 and offset (h - l) / 2 the
   * reach is r + l below the brick and r + h above it (a reconstruction read a step along a
   * known direction from the points of the brick).
   */
  std::array<double, 3> ReachOffset = { { 0.0, 0.0, 0.0 } };

  /** The sites [first, last] of one axis (0 .. n - 1) whose position index + shift lies in
   * brick b's region grown by `reach` and moved by ReachOffset (unbounded outside at the end
   * bricks). */
  void SiteRange(int axis, Index b, double reach, double shift, Index& first, Index& last) const
  {
    const Index n = this->Samples[axis];
    const double offset = this->ReachOffset[axis];
    const double lo = static_cast<double>(b * this->BrickSize) - reach - shift + offset;
    const double hi = static_cast<double>((b + 1) * this->BrickSize) + reach - shift + offset;
    first = b == 0 ? 0 : std::max<Index>(0, static_cast<Index>(std::ceil(lo)));
    last = b == this->Bricks[axis] - 1 ? n - 1
                                       : std::min<Index>(n - 1, static_cast<Index>(std::floor(hi)));
  }

  /**
   * Builds Min, Max and HasNaN from component `component` of `values`
   * (`components` per sample, VTK point order over nx x ny x nz). `bcc`: the
   * storage is a BCC volume whose plane 0 has parity `firstParity` (absolute
   * k mod 2); `reach`: the kernel's reach per axis in storage indices
   * (KernelIndexReach). `parallelFor(begin, end, f)` runs f(b, e) over
   * sub-ranges of [begin, end) (planes, then brick layers), possibly at once.
   * Marks every brick occupied. False (grid emptied) for empty dimensions, a
   * brick size below 1, a negative or NaN reach or a bad component.
   */
  template <typename T, typename ParallelFor>
  bool Build(const T* values, int components, int component, const Index dims[3], bool bcc,
    int firstParity, const std::array<double, 3>& reach, const ParallelFor& parallelFor)
  {
    this->Clear();
    if (!values || components < 1 || component < 0 || component >= components ||
      this->BrickSize < 1 || dims[0] < 1 || dims[1] < 1 || dims[2] < 1 || !(reach[0] >= 0.0) ||
      !(reach[1] >= 0.0) || !(reach[2] >= 0.0))
    {
      return false;
    }
    const Index B = this->BrickSize;
    for (int a = 0; a < 3; ++a)
    {
      this->Samples[a] = dims[a];
      this->Bricks[a] = (dims[a] + B - 1) / B;
    }
    const Index nx = dims[0], ny = dims[1], nz = dims[2];
    const Index nbx = this->Bricks[0], nby = this->Bricks[1], nbz = this->Bricks[2];
    const double inf = std::numeric_limits<double>::infinity();
    // Stage 1+2 per plane: min/max per (plane, brick row, brick column).
    const std::size_t planeBricks = static_cast<std::size_t>(nbx * nby);
    std::vector<double> planeMin(static_cast<std::size_t>(nz) * planeBricks, inf);
    std::vector<double> planeMax(static_cast<std::size_t>(nz) * planeBricks, -inf);
    std::vector<unsigned char> planeNaN(static_cast<std::size_t>(nz) * planeBricks, 0);
    // The BCC reconstructions clamp a site beyond the first or last plane to that plane's
    // texel of the same storage index, half a sample away in x and y (the parity changes):
    // the edge planes again with half a sample more reach, for the layers that read beyond.
    std::vector<double> edgeMin(2 * planeBricks, inf), edgeMax(2 * planeBricks, -inf);
    std::vector<unsigned char> edgeNaN(2 * planeBricks, 0);
    const double edgeGrowth = bcc ? 0.5 : 0.0;
    const auto reducePlane = [&](Index k, double growth, double* outMin, double* outMax,
                               unsigned char* outNaN, std::vector<double>& rowMin,
                               std::vector<double>& rowMax, std::vector<unsigned char>& rowNaN)
    {
      const double shift = bcc ? 0.5 * ((k + firstParity) & 1) : 0.0;
      for (Index j = 0; j < ny; ++j)
      {
        const T* row = values + static_cast<std::size_t>((k * ny + j) * nx) * components + component;
        for (Index bx = 0; bx < nbx; ++bx)
        {
          Index i0, i1;
          this->SiteRange(0, bx, reach[0] + growth, shift, i0, i1);
          double lo = inf, hi = -inf;
          unsigned char nan = 0;
          for (Index i = i0; i <= i1; ++i)
          {
            const double v = static_cast<double>(row[static_cast<std::size_t>(i) * components]);
            if (std::isnan(v))
            {
              nan = 1;
            }
            else
            {
              lo = std::min(lo, v);
              hi = std::max(hi, v);
            }
          }
          const std::size_t r = static_cast<std::size_t>(j * nbx + bx);
          rowMin[r] = lo;
          rowMax[r] = hi;
          rowNaN[r] = nan;
        }
      }
      for (Index by = 0; by < nby; ++by)
      {
        Index j0, j1;
        this->SiteRange(1, by, reach[1] + growth, shift, j0, j1);
        for (Index bx = 0; bx < nbx; ++bx)
        {
          const std::size_t p = static_cast<std::size_t>(by * nbx + bx);
          for (Index j = j0; j <= j1; ++j)
          {
            const std::size_t r = static_cast<std::size_t>(j * nbx + bx);
            outMin[p] = std::min(outMin[p], rowMin[r]);
            outMax[p] = std::max(outMax[p], rowMax[r]);
            outNaN[p] |= rowNaN[r];
          }
        }
      }
    };
    parallelFor(0, nz + 2,
      [&](Index kb, Index ke)
      {
        std::vector<double> rowMin(static_cast<std::size_t>(ny * nbx));
        std::vector<double> rowMax(rowMin.size());
        std::vector<unsigned char> rowNaN(rowMin.size());
        for (Index k = kb; k < ke; ++k)
        {
          if (k < nz)
          {
            const std::size_t p = static_cast<std::size_t>(k) * planeBricks;
            reducePlane(k, 0.0, &planeMin[p], &planeMax[p], &planeNaN[p], rowMin, rowMax, rowNaN);
          }
          else
          {
            const std::size_t e = static_cast<std::size_t>(k - nz) * planeBricks;
            reducePlane(k == nz ? 0 : nz - 1, edgeGrowth, &edgeMin[e], &edgeMax[e], &edgeNaN[e],
              rowMin, rowMax, rowNaN);
          }
        }
      });
    // Stage 3: over the planes in reach of each brick layer.
    const std::size_t count = static_cast<std::size_t>(this->NumberOfBricks());
    this->Min.assign(count, inf);
    this->Max.assign(count, -inf);
    this->HasNaN.assign(count, 0);
    this->Occupied.assign(count, 1);
    parallelFor(0, nbz,
      [&](Index zb, Index ze)
      {
        for (Index bz = zb; bz < ze; ++bz)
        {
          Index k0, k1;
          this->SiteRange(2, bz, reach[2], 0.0, k0, k1);
          const auto merge = [&](const double* lo, const double* hi, const unsigned char* nan)
          {
            for (std::size_t q = 0; q < planeBricks; ++q)
            {
              const std::size_t b = static_cast<std::size_t>(bz) * planeBricks + q;
              this->Min[b] = std::min(this->Min[b], lo[q]);
              this->Max[b] = std::max(this->Max[b], hi[q]);
              this->HasNaN[b] |= nan[q];
            }
          };
          for (Index k = k0; k <= k1; ++k)
          {
            const std::size_t p = static_cast<std::size_t>(k) * planeBricks;
            merge(&planeMin[p], &planeMax[p], &planeNaN[p]);
          }
          // Layers whose reach crosses the first or last plane read clamped sites there.
          if (bz == 0 || static_cast<double>(bz * B) - reach[2] + this->ReachOffset[2] < 0.0)
          {
            merge(&edgeMin[0], &edgeMax[0], &edgeNaN[0]);
          }
          if (bz == nbz - 1 ||
            static_cast<double>((bz + 1) * B) + reach[2] + this->ReachOffset[2] > nz - 1)
          {
            merge(&edgeMin[planeBricks], &edgeMax[planeBricks], &edgeNaN[planeBricks]);
          }
        }
      });
    return true;
  }

  /** Build() running serially. */
  template <typename T>
  bool Build(const T* values, int components, int component, const Index dims[3], bool bcc,
    int firstParity, const std::array<double, 3>& reach)
  {
    return this->Build(values, components, component, dims, bcc, firstParity, reach,
      [](Index b, Index e, const std::function<void(Index, Index)>& f) { f(b, e); });
  }

  /**
   * Makes a grid built on a storage grown by `margin` bricks (margin * BrickSize samples) on
   * every side of every axis the grid of the inner storage: the inner bricks keep their
   * min/max, and the first and last brick of each axis take in the margin's bricks beyond
   * them (as they extend beyond the volume). For values that exist beyond the samples (the
   * prefiltered coefficients a reconstruction reads past the volume's faces). Marks every
   * brick occupied. False (grid unchanged) where an axis has no inner brick.
   */
  bool ShrinkMargin(Index margin)
  {
    std::array<Index, 3> inner;
    for (int a = 0; a < 3; ++a)
    {
      inner[a] = this->Bricks[a] - 2 * margin;
      if (margin < 0 || inner[a] < 1)
      {
        return false;
      }
    }
    const std::size_t count = static_cast<std::size_t>(inner[0] * inner[1] * inner[2]);
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> lo(count, inf), hi(count, -inf);
    std::vector<unsigned char> nan(count, 0);
    // The bricks of the grown grid that inner brick b of an axis takes in.
    const auto span = [&](int a, Index b, Index& first, Index& last)
    {
      first = b == 0 ? 0 : b + margin;
      last = b == inner[a] - 1 ? this->Bricks[a] - 1 : b + margin;
    };
    for (Index z = 0; z < inner[2]; ++z)
    {
      Index z0, z1;
      span(2, z, z0, z1);
      for (Index y = 0; y < inner[1]; ++y)
      {
        Index y0, y1;
        span(1, y, y0, y1);
        for (Index x = 0; x < inner[0]; ++x)
        {
          Index x0, x1;
          span(0, x, x0, x1);
          const std::size_t b = static_cast<std::size_t>(x + inner[0] * (y + inner[1] * z));
          for (Index gz = z0; gz <= z1; ++gz)
          {
            for (Index gy = y0; gy <= y1; ++gy)
            {
              for (Index gx = x0; gx <= x1; ++gx)
              {
                const std::size_t g = static_cast<std::size_t>(this->BrickIndex(gx, gy, gz));
                lo[b] = std::min(lo[b], this->Min[g]);
                hi[b] = std::max(hi[b], this->Max[g]);
                nan[b] |= this->HasNaN[g];
              }
            }
          }
        }
      }
    }
    for (int a = 0; a < 3; ++a)
    {
      this->Samples[a] = std::max<Index>(1, this->Samples[a] - 2 * margin * this->BrickSize);
    }
    this->Bricks = inner;
    this->Min = std::move(lo);
    this->Max = std::move(hi);
    this->HasNaN = std::move(nan);
    this->Occupied.assign(count, 1);
    return true;
  }

  /**
   * Marks each brick empty (Occupied 0) where `isEmpty(min, max)` holds and
   * the brick has no NaN and at least one site; occupied otherwise. O(bricks)
   * calls. Returns the number of empty bricks.
   */
  template <typename IsEmpty>
  Index Classify(const IsEmpty& isEmpty)
  {
    Index empty = 0;
    for (std::size_t b = 0; b < this->Occupied.size(); ++b)
    {
      const bool skip = !this->HasNaN[b] && this->Min[b] <= this->Max[b] &&
        isEmpty(this->Min[b], this->Max[b]);
      this->Occupied[b] = skip ? 0 : 1;
      empty += skip ? 1 : 0;
    }
    return empty;
  }

  /**
   * Per brick, the chessboard (L-infinity) distance in bricks to the nearest brick of the
   * other state, capped at `cap` (1 to 255): `toOccupied` (0 on occupied bricks) and
   * `toEmpty` (0 on empty bricks), one byte each, x fastest. A brick b with distance d >= 1
   * has every brick within |b' - b|_inf < d in its own state, so a ray in b can leap, or go
   * without a test, to the exit of that box of (2 d - 1)^3 bricks (where the box reaches the
   * first or last brick of an axis, it extends beyond it as those bricks do). The two-pass
   * chamfer transform with unit weights on the 26-neighbourhood, exact for the chessboard
   * metric (Rosenfeld and Pfaltz, J. ACM 13(4), 1966; Borgefors, CVGIP 27(3), 1984, in 3-D).
   * O(bricks); bricks outside the grid are not sources.
   */
  void StateDistances(int cap, std::vector<unsigned char>& toOccupied,
    std::vector<unsigned char>& toEmpty) const
  {
    cap = std::min(255, std::max(1, cap));
    const std::size_t count = this->Occupied.size();
    toOccupied.assign(count, 0);
    toEmpty.assign(count, 0);
    for (int state = 0; state < 2; ++state)
    {
      // Sources: the bricks of state `state` (occupied for toOccupied).
      std::vector<unsigned char>& d = state == 1 ? toOccupied : toEmpty;
      for (std::size_t b = 0; b < count; ++b)
      {
        d[b] = (this->Occupied[b] != 0) == (state == 1) ? 0 : static_cast<unsigned char>(cap);
      }
      const Index n[3] = { this->Bricks[0], this->Bricks[1], this->Bricks[2] };
      for (int pass = 0; pass < 2; ++pass)
      {
        const int dir = pass == 0 ? 1 : -1;
        for (Index zz = 0; zz < n[2]; ++zz)
        {
          const Index z = pass == 0 ? zz : n[2] - 1 - zz;
          for (Index yy = 0; yy < n[1]; ++yy)
          {
            const Index y = pass == 0 ? yy : n[1] - 1 - yy;
            for (Index xx = 0; xx < n[0]; ++xx)
            {
              const Index x = pass == 0 ? xx : n[0] - 1 - xx;
              unsigned char& here = d[static_cast<std::size_t>(this->BrickIndex(x, y, z))];
              if (here == 0)
              {
                continue;
              }
              // The 13 neighbours that precede (x, y, z) in this pass's scan order.
              for (int dz = -1; dz <= 0; ++dz)
              {
                for (int dy = -1; dy <= 1; ++dy)
                {
                  for (int dx = -1; dx <= 1; ++dx)
                  {
                    if (dz == 0 && (dy > 0 || (dy == 0 && dx >= 0)))
                    {
                      continue;
                    }
                    const Index qx = x + dir * dx, qy = y + dir * dy, qz = z + dir * dz;
                    if (qx < 0 || qy < 0 || qz < 0 || qx >= n[0] || qy >= n[1] || qz >= n[2])
                    {
                      continue;
                    }
                    const int v = d[static_cast<std::size_t>(this->BrickIndex(qx, qy, qz))] + 1;
                    if (v < here)
                    {
                      here = static_cast<unsigned char>(v);
                    }
                  }
                }
              }
            }
          }
        }
      }
    }
  }

  /** The brick holding continuous storage index u (clamped to the grid). */
  std::array<Index, 3> BrickOf(const double u[3]) const
  {
    std::array<Index, 3> b;
    for (int a = 0; a < 3; ++a)
    {
      const double f = std::floor(u[a] / this->BrickSize);
      b[a] = f < 0.0 ? 0
                     : std::min<Index>(this->Bricks[a] - 1,
                         static_cast<Index>(std::min(f, static_cast<double>(this->Bricks[a]))));
    }
    return b;
  }

  void Clear()
  {
    this->Samples = { { 0, 0, 0 } };
    this->Bricks = { { 0, 0, 0 } };
    this->Min.clear();
    this->Max.clear();
    this->HasNaN.clear();
    this->Occupied.clear();
  }
};

}

#endif
