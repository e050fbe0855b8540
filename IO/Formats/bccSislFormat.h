/**
 * bccSislFormat.h: VTK-free layout of sisl BCC lattice files.
 *
 * The binary BCC lattice files of the sisl library (github.com/jjh13/sisl,
 * vtkBCCSislReader / vtkBCCSislWriter). Layout established from
 * include/sisl/lattice/3d/body_centered_cubic.hpp (dump_to_stream and the
 * stream constructor) and include/sisl/memory/array.hpp (array_n::
 * dump_to_stream / read_from_stream), commit e4c276e:
 *   offset  0: uint32 signature 'BBCC' (0x42424343) in the writer's byte order
 *   offset  4: int32 nx, ny, nz: the lattice holds the integer sites of
 *              [0,nx] x [0,ny] x [0,nz] with x = y = z (mod 2)
 *   offset 16: uint32 array signature 0x53534c41
 *   offset 20: uint32 array dimensions anx = ceil((nx+1)/2),
 *              any = ceil((ny+1)/2), anz = nz + 1
 *   offset 32: anx*any*anz samples of the (unrecorded) element type, row
 *              major with the LAST index fastest: (ax*any + ay)*anz + az.
 * Site (x, y, z) is stored at ax = (x - z%2)/2, ay = (y - z%2)/2, az = z,
 * which is the suite's storage index (i, j, k) of the doubled lattice
 * coordinates (X, Y, Z) = (x, y, z) (bccLattice.h, LatticeToIndex).
 *
 * The header is parsed, validated and written here; the element type is not
 * recorded (the sidecar, bccSidecar.h, or a warned inference names it).
 */
#ifndef bccSislFormat_h
#define bccSislFormat_h

#include "bccFileAccess.h"

#include <cstdint>
#include <string>

namespace bcc
{
namespace io
{

constexpr std::uint32_t SislLatticeSignature = 0x42424343u; // 'BBCC'
constexpr std::uint32_t SislArraySignature = 0x53534c41u;
constexpr std::uint64_t SislHeaderSize = 32;

struct SislHeader
{
  /** Inclusive integer extent [0,n] of the sites per axis. */
  std::int32_t LatticeExtent[3] = { 0, 0, 0 };
  /** Stored array dimensions (anx, any, anz) = our storage dimensions. */
  std::uint32_t ArrayDimensions[3] = { 0, 0, 0 };
  /** Byte order of the file (sisl writes its host's). */
  ByteOrder Order = ByteOrder::Little;
};

/** sisl's array dimension for a lattice extent n: ceil((n+1)/2) (x, y) or n+1 (z). */
inline std::uint64_t SislArrayDimension(int axis, std::int64_t n)
{
  return axis < 2 ? std::uint64_t((n + 2) / 2) : std::uint64_t(n + 1);
}

/**
 * Parses and validates the 32-byte header at the start of `bytes`.
 */
inline std::string ParseSislHeader(const unsigned char* bytes, std::uint64_t size, SislHeader& h)
{
  if (size < SislHeaderSize)
  {
    std::ostringstream msg;
    msg << "the file has " << size << " bytes, fewer than the " << SislHeaderSize
        << "-byte sisl header";
    return msg.str();
  }
  if (DecodeUInt32(bytes, ByteOrder::Little) == SislLatticeSignature)
  {
    h.Order = ByteOrder::Little;
  }
  else if (DecodeUInt32(bytes, ByteOrder::Big) == SislLatticeSignature)
  {
    h.Order = ByteOrder::Big;
  }
  else
  {
    char found[64];
    std::snprintf(found, sizeof(found), "%02x %02x %02x %02x", bytes[0], bytes[1], bytes[2],
      bytes[3]);
    return std::string("not a sisl BCC lattice file: the signature bytes are ") + found +
      ", expected 43 43 42 42 ('CCBB', little-endian) or 42 42 43 43 ('BBCC', big-endian)";
  }
  const char* axes = "xyz";
  for (int a = 0; a < 3; ++a)
  {
    h.LatticeExtent[a] = static_cast<std::int32_t>(DecodeUInt32(bytes + 4 + 4 * a, h.Order));
    if (h.LatticeExtent[a] < 0)
    {
      std::ostringstream msg;
      msg << "negative lattice extent n" << axes[a] << " = " << h.LatticeExtent[a];
      return msg.str();
    }
  }
  const std::uint32_t arraySignature = DecodeUInt32(bytes + 16, h.Order);
  if (arraySignature != SislArraySignature)
  {
    std::ostringstream msg;
    msg << "bad sisl array signature 0x" << std::hex << arraySignature << ", expected 0x"
        << SislArraySignature;
    return msg.str();
  }
  for (int a = 0; a < 3; ++a)
  {
    h.ArrayDimensions[a] = DecodeUInt32(bytes + 20 + 4 * a, h.Order);
    const std::uint64_t expected = SislArrayDimension(a, h.LatticeExtent[a]);
    if (h.ArrayDimensions[a] != expected)
    {
      std::ostringstream msg;
      msg << "array dimension " << axes[a] << " = " << h.ArrayDimensions[a]
          << " disagrees with the lattice extent n" << axes[a] << " = " << h.LatticeExtent[a]
          << " (expected " << expected << ")";
      return msg.str();
    }
  }
  return std::string();
}

/**
 * The element size of a file whose header is `h`: `requested` when non-zero
 * (then the file size must match it exactly), otherwise inferred as the
 * payload size divided by the sample count (which must divide exactly and be
 * 1, 2, 4 or 8).
 */
inline std::string ResolveSislElementSize(
  const SislHeader& h, std::uint64_t fileSize, std::uint64_t requested, std::uint64_t& elementSize)
{
  VolumeShape shape;
  for (int a = 0; a < 3; ++a)
  {
    shape.Dimensions[a] = h.ArrayDimensions[a];
  }
  shape.ElementSize = requested ? requested : 1;
  std::uint64_t samples, bytes;
  std::string error = ComputeVolumeSizes(shape, samples, bytes);
  if (!error.empty())
  {
    return error;
  }
  if (fileSize < SislHeaderSize)
  {
    return "the file is shorter than the sisl header";
  }
  if (requested)
  {
    error = CheckFileSize(fileSize, SislHeaderSize, bytes);
    if (error.empty())
    {
      elementSize = requested;
    }
    return error;
  }
  const std::uint64_t payload = fileSize - SislHeaderSize;
  const std::uint64_t inferred = payload / samples;
  if (payload % samples != 0 || (inferred != 1 && inferred != 2 && inferred != 4 && inferred != 8))
  {
    std::ostringstream msg;
    msg << "the payload (" << payload << " bytes) is not " << samples
        << " samples of 1, 2, 4 or 8 bytes: the file is truncated or its header is wrong";
    return msg.str();
  }
  elementSize = inferred;
  return std::string();
}

/**
 * The header sisl would write for storage dimensions (n0, n1, n2): lattice
 * extent (2 n0 - 1, 2 n1 - 1, n2 - 1), so that its array dimensions are
 * exactly (n0, n1, n2) with no padding.
 */
inline std::string MakeSislHeader(const std::uint64_t dims[3], ByteOrder order, SislHeader& h)
{
  const char* axes = "xyz";
  for (int a = 0; a < 3; ++a)
  {
    const std::uint64_t limit = a < 2 ? (std::uint64_t(1) << 30) : (std::uint64_t(1) << 31);
    if (dims[a] == 0 || dims[a] > limit)
    {
      std::ostringstream msg;
      msg << "dimension " << axes[a] << " = " << dims[a] << " cannot be stored (1 to " << limit
          << " allowed: sisl's lattice extent is a 32-bit int)";
      return msg.str();
    }
    h.LatticeExtent[a] = static_cast<std::int32_t>(a < 2 ? 2 * dims[a] - 1 : dims[a] - 1);
    h.ArrayDimensions[a] = static_cast<std::uint32_t>(dims[a]);
  }
  h.Order = order;
  return std::string();
}

inline void EncodeSislHeader(const SislHeader& h, unsigned char bytes[SislHeaderSize])
{
  EncodeUInt32(SislLatticeSignature, h.Order, bytes);
  for (int a = 0; a < 3; ++a)
  {
    EncodeUInt32(static_cast<std::uint32_t>(h.LatticeExtent[a]), h.Order, bytes + 4 + 4 * a);
  }
  EncodeUInt32(SislArraySignature, h.Order, bytes + 16);
  for (int a = 0; a < 3; ++a)
  {
    EncodeUInt32(h.ArrayDimensions[a], h.Order, bytes + 20 + 4 * a);
  }
}

/**
 * Number of stored sisl samples outside sisl's box: with nx even the last ax
 * entry of every odd plane sits at x = nx + 1 (likewise y); sisl never
 * writes those and stores T() there.
 */
inline std::uint64_t SislPaddingSampleCount(const SislHeader& h)
{
  const std::uint64_t n0 = h.ArrayDimensions[0], n1 = h.ArrayDimensions[1];
  const std::uint64_t oddPlanes = h.ArrayDimensions[2] / 2;
  const bool padX = h.LatticeExtent[0] % 2 == 0, padY = h.LatticeExtent[1] % 2 == 0;
  const std::uint64_t inBox = (padX ? n0 - 1 : n0) * (padY ? n1 - 1 : n1);
  return oddPlanes * (n0 * n1 - inBox);
}

/**
 * sisl stores the slab ax = const as any x anz elements (az fastest); our
 * storage is x fastest: element (ax, ay, az) at ax + n0 (ay + n1 az).
 * Scatter copies one slab into storage, Gather the reverse.
 */
/**
 * Scatters the slab of constant ax of a sisl file (any x anz samples, az
 * fastest) into storage that holds only the storage box [lo, hi] (inclusive,
 * lo[0] <= ax <= hi[0]), x fastest: the samples (ax, ay, az) of the box.
 */
inline void ScatterSislSlabBox(const unsigned char* slab, std::uint64_t ax,
  const std::uint64_t dims[3], const std::uint64_t lo[3], const std::uint64_t hi[3],
  unsigned elementSize, unsigned char* storage)
{
  const std::uint64_t b0 = hi[0] - lo[0] + 1, b1 = hi[1] - lo[1] + 1;
  for (std::uint64_t ay = lo[1]; ay <= hi[1]; ++ay)
  {
    const unsigned char* row = slab + (ay * dims[2] + lo[2]) * elementSize;
    for (std::uint64_t az = lo[2]; az <= hi[2]; ++az, row += elementSize)
    {
      std::memcpy(storage + ((ax - lo[0]) + b0 * ((ay - lo[1]) + b1 * (az - lo[2]))) * elementSize,
        row, elementSize);
    }
  }
}

/** ScatterSislSlabBox for the whole storage box. */
inline void ScatterSislSlab(const unsigned char* slab, std::uint64_t ax, const std::uint64_t dims[3],
  unsigned elementSize, unsigned char* storage)
{
  const std::uint64_t lo[3] = { 0, 0, 0 };
  const std::uint64_t hi[3] = { dims[0] - 1, dims[1] - 1, dims[2] - 1 };
  ScatterSislSlabBox(slab, ax, dims, lo, hi, elementSize, storage);
}

inline void GatherSislSlab(const unsigned char* storage, std::uint64_t ax,
  const std::uint64_t dims[3], unsigned elementSize, unsigned char* slab)
{
  const std::uint64_t n0 = dims[0], n1 = dims[1], n2 = dims[2];
  for (std::uint64_t ay = 0; ay < n1; ++ay)
  {
    for (std::uint64_t az = 0; az < n2; ++az, slab += elementSize)
    {
      std::memcpy(slab, storage + (ax + n0 * (ay + n1 * az)) * elementSize, elementSize);
    }
  }
}

} // namespace io
} // namespace bcc

#endif
