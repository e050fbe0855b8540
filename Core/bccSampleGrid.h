/**
 * @file bccSampleGrid.h
 * @brief VTK-free read access to the samples of a BCC (or Cartesian) volume
 *        with a documented out-of-domain policy.
 *
 * The reconstruction kernels (bccReconstruction*.h) read samples only through
 * SampleGrid, so what happens beyond the volume is decided in one place:
 *
 * - Clamp: a sample outside the extent takes the value of the nearest sample
 *   of the same sub-lattice inside it (indices clamped per axis; a plane
 *   index k is clamped to the nearest plane of the same parity). The volume
 *   behaves as if its boundary samples repeated outwards.
 * - Constant: a sample outside the extent has the value Constant.
 * - NaN: a sample outside the extent is NaN, so every reconstruction whose
 *   support reaches beyond the volume is NaN (the domain is then exactly the
 *   region where the scheme needs only real samples).
 *
 * SampleGridOf<T> reads samples stored as T (the volume's own array: a uint8
 * volume is read as bytes, never copied to doubles); every value it returns
 * is a double. SampleGrid is SampleGridOf<double>.
 */
#ifndef bccSampleGrid_h
#define bccSampleGrid_h

#include "bccLattice.h"

#include <algorithm>
#include <limits>

namespace bcc
{
enum class OutOfDomain
{
  Clamp = 0,
  Constant = 1,
  NaN = 2
};

template <typename T>
struct SampleGridOf
{
  using ValueType = T;
  const T* Data = nullptr; ///< one value per sample, x fastest (point-id order)
  Extent Box;                   ///< the samples' extent (absolute indices)
  Geometry Lattice;             ///< origin and spacing
  bool IsBCC = true;            ///< false: a Cartesian grid (no plane shift)
  OutOfDomain Policy = OutOfDomain::Clamp;
  double Constant = 0.0;

  /** Value of the sample with absolute storage index (i, j, k). */
  double At(Index i, Index j, Index k) const
  {
    if (Box.ContainsIndex(i, j, k))
    {
      return static_cast<double>(Data[Box.PointId(i, j, k)]);
    }
    switch (Policy)
    {
      case OutOfDomain::Constant:
        return Constant;
      case OutOfDomain::NaN:
        return std::numeric_limits<double>::quiet_NaN();
      default:
        break;
    }
    if (Box.IsEmpty())
    {
      return std::numeric_limits<double>::quiet_NaN();
    }
    const Index ci = std::min(std::max(i, Box.Lo[0]), Box.Hi[0]);
    const Index cj = std::min(std::max(j, Box.Lo[1]), Box.Hi[1]);
    Index ck = std::min(std::max(k, Box.Lo[2]), Box.Hi[2]);
    if (IsBCC && Parity(ck) != Parity(k))
    {
      // Nearest plane of the same sub-lattice, if the box has one.
      const Index inward = (k < Box.Lo[2]) ? ck + 1 : ck - 1;
      if (inward >= Box.Lo[2] && inward <= Box.Hi[2])
      {
        ck = inward;
      }
    }
    return static_cast<double>(Data[Box.PointId(ci, cj, ck)]);
  }

  /** Value of a BCC lattice site given in doubled lattice coordinates. */
  double AtSite(const Lattice3& L) const
  {
    const auto ijk = LatticeToIndex(L);
    return At(ijk[0], ijk[1], ijk[2]);
  }

  /** The same geometry and policy over samples stored as U at `data`. */
  template <typename U>
  SampleGridOf<U> Retyped(const U* data) const
  {
    SampleGridOf<U> grid;
    grid.Data = data;
    grid.Box = Box;
    grid.Lattice = Lattice;
    grid.IsBCC = IsBCC;
    grid.Policy = Policy;
    grid.Constant = Constant;
    return grid;
  }
};

using SampleGrid = SampleGridOf<double>;
}

#endif
