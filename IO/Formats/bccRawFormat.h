/**
 * bccRawFormat.h: VTK-free layout of the suite's headerless raw files
 * (vtkBCCRawReader / vtkBCCRawWriter): the samples of an (nx, ny, nz) storage
 * box, x fastest, each sample's components contiguous, either in plane order
 * k = 0, 1, 2, ... (INTERLEAVED_PLANES, the thesis's eq. 1.9 storage) or all
 * even planes first, then all odd planes (SEPARATE_COSETS: the primary
 * sub-lattice, then the secondary). What the file does not record is in its
 * sidecar (bccSidecar.h).
 */
#ifndef bccRawFormat_h
#define bccRawFormat_h

#include "bccFileAccess.h"

#include <cstdint>

namespace bcc
{
namespace io
{

enum class RawLayout : int
{
  InterleavedPlanes = 0,
  SeparateCosets = 1
};

/**
 * The position in a raw file of storage plane k of a volume with n2 planes.
 * SEPARATE_COSETS stores the ceil(n2/2) even planes first, then the odd ones.
 */
inline std::uint64_t RawFilePlane(std::uint64_t k, std::uint64_t n2, RawLayout layout)
{
  if (layout == RawLayout::InterleavedPlanes)
  {
    return k;
  }
  return (k % 2 == 0) ? k / 2 : (n2 + 1) / 2 + k / 2;
}

} // namespace io
} // namespace bcc

#endif
