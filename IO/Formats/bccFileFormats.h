/**
 * bccFileFormats.h: VTK-free core of the suite's BCC file readers and writers.
 *
 * Two formats:
 *  - Headerless raw files (vtkBCCRawReader / vtkBCCRawWriter): the samples of
 *    an (nx, ny, nz) storage box, x fastest, each sample's components
 *    contiguous, either in plane order k = 0, 1, 2, ... (INTERLEAVED_PLANES,
 *    the thesis's eq. 1.9 storage) or all even planes first, then all odd
 *    planes (SEPARATE_COSETS: the primary sub-lattice, then the secondary).
 *  - The binary BCC lattice files of the sisl library (github.com/jjh13/sisl,
 *    vtkBCCSislReader / vtkBCCSislWriter). Layout established from
 *    include/sisl/lattice/3d/body_centered_cubic.hpp (dump_to_stream and the
 *    stream constructor) and include/sisl/memory/array.hpp (array_n::
 *    dump_to_stream / read_from_stream), commit e4c276e:
 *      offset  0: uint32 signature 'BBCC' (0x42424343) in the writer's byte order
 *      offset  4: int32 nx, ny, nz: the lattice holds the integer sites of
 *                 [0,nx] x [0,ny] x [0,nz] with x = y = z (mod 2)
 *      offset 16: uint32 array signature 0x53534c41
 *      offset 20: uint32 array dimensions anx = ceil((nx+1)/2),
 *                 any = ceil((ny+1)/2), anz = nz + 1
 *      offset 32: anx*any*anz samples of the (unrecorded) element type, row
 *                 major with the LAST index fastest: (ax*any + ay)*anz + az.
 *    Site (x, y, z) is stored at ax = (x - z%2)/2, ay = (y - z%2)/2, az = z,
 *    which is the suite's storage index (i, j, k) of the doubled lattice
 *    coordinates (X, Y, Z) = (x, y, z) (bccLattice.h, LatticeToIndex).
 *
 * Everything here works on byte buffers and sizes, checks every size product
 * for 64-bit overflow and reports problems as a readable error string (empty
 * on success). It is shared by the VTK readers/writers and by the fuzz
 * harness (Testing/Fuzz).
 */
#ifndef bccFileFormats_h
#define bccFileFormats_h

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace bcc
{
namespace io
{

//------------------------------------------------------------------------------
// Byte order and element swapping.

enum class ByteOrder : int
{
  Little = 0,
  Big = 1
};

inline ByteOrder HostByteOrder()
{
  const std::uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  return first == 1 ? ByteOrder::Little : ByteOrder::Big;
}

/** Reverse the bytes of each of `count` elements of `elementSize` bytes. */
inline void SwapBytes(void* data, std::uint64_t count, unsigned elementSize)
{
  if (elementSize < 2)
  {
    return;
  }
  auto* bytes = static_cast<unsigned char*>(data);
  for (std::uint64_t e = 0; e < count; ++e, bytes += elementSize)
  {
    for (unsigned a = 0, b = elementSize - 1; a < b; ++a, --b)
    {
      const unsigned char t = bytes[a];
      bytes[a] = bytes[b];
      bytes[b] = t;
    }
  }
}

/** A 32-bit word read from 4 bytes in the given byte order. */
inline std::uint32_t DecodeUInt32(const unsigned char* bytes, ByteOrder order)
{
  if (order == ByteOrder::Little)
  {
    return std::uint32_t(bytes[0]) | (std::uint32_t(bytes[1]) << 8) |
      (std::uint32_t(bytes[2]) << 16) | (std::uint32_t(bytes[3]) << 24);
  }
  return std::uint32_t(bytes[3]) | (std::uint32_t(bytes[2]) << 8) |
    (std::uint32_t(bytes[1]) << 16) | (std::uint32_t(bytes[0]) << 24);
}

inline void EncodeUInt32(std::uint32_t value, ByteOrder order, unsigned char* bytes)
{
  for (int b = 0; b < 4; ++b)
  {
    const unsigned char byte = static_cast<unsigned char>((value >> (8 * b)) & 0xffu);
    bytes[order == ByteOrder::Little ? b : 3 - b] = byte;
  }
}

//------------------------------------------------------------------------------
// Overflow-safe size arithmetic.

/** r = a * b; false when the product does not fit 64 bits. */
inline bool MultiplyChecked(std::uint64_t a, std::uint64_t b, std::uint64_t& r)
{
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a)
  {
    return false;
  }
  r = a * b;
  return true;
}

/** r = a + b; false when the sum does not fit 64 bits. */
inline bool AddChecked(std::uint64_t a, std::uint64_t b, std::uint64_t& r)
{
  if (b > std::numeric_limits<std::uint64_t>::max() - a)
  {
    return false;
  }
  r = a + b;
  return true;
}

/**
 * The shape of a stored volume: storage dimensions (n0, n1, n2), components
 * per sample and bytes per component.
 */
struct VolumeShape
{
  std::uint64_t Dimensions[3] = { 0, 0, 0 };
  std::uint64_t Components = 1;
  std::uint64_t ElementSize = 1;
};

/**
 * Validates a shape (positive sizes, storage indices that fit a VTK int
 * extent) and computes its sample count and byte count without overflow.
 */
inline std::string ComputeVolumeSizes(
  const VolumeShape& shape, std::uint64_t& sampleCount, std::uint64_t& byteCount)
{
  const char* axes = "xyz";
  for (int a = 0; a < 3; ++a)
  {
    if (shape.Dimensions[a] == 0)
    {
      return std::string("dimension ") + axes[a] + " is zero";
    }
    // Storage index n - 1 must fit a signed 32-bit extent.
    if (shape.Dimensions[a] - 1 > std::uint64_t(std::numeric_limits<std::int32_t>::max()))
    {
      std::ostringstream msg;
      msg << "dimension " << axes[a] << " = " << shape.Dimensions[a]
          << " exceeds the largest supported extent (2^31)";
      return msg.str();
    }
  }
  if (shape.Components == 0)
  {
    return "number of components is zero";
  }
  if (shape.ElementSize == 0)
  {
    return "element size is zero";
  }
  std::uint64_t n = shape.Dimensions[0];
  if (!MultiplyChecked(n, shape.Dimensions[1], n) || !MultiplyChecked(n, shape.Dimensions[2], n))
  {
    std::ostringstream msg;
    msg << "the sample count " << shape.Dimensions[0] << " x " << shape.Dimensions[1] << " x "
        << shape.Dimensions[2] << " overflows 64 bits";
    return msg.str();
  }
  std::uint64_t bytes;
  if (!MultiplyChecked(n, shape.Components, bytes) ||
    !MultiplyChecked(bytes, shape.ElementSize, bytes) ||
    bytes > std::uint64_t(std::numeric_limits<std::int64_t>::max()))
  {
    std::ostringstream msg;
    msg << "the payload of " << n << " samples x " << shape.Components << " components x "
        << shape.ElementSize << " bytes overflows 63 bits";
    return msg.str();
  }
  sampleCount = n;
  byteCount = bytes;
  return std::string();
}

/**
 * Checks that a file of `fileSize` bytes holds exactly `headerSize` bytes of
 * header followed by `payloadSize` bytes of samples.
 */
inline std::string CheckFileSize(
  std::uint64_t fileSize, std::uint64_t headerSize, std::uint64_t payloadSize)
{
  std::ostringstream msg;
  if (headerSize > fileSize)
  {
    msg << "the header size (" << headerSize << " bytes) is beyond the end of the file ("
        << fileSize << " bytes)";
    return msg.str();
  }
  std::uint64_t expected;
  if (!AddChecked(headerSize, payloadSize, expected))
  {
    return "header size plus payload size overflows 64 bits";
  }
  if (fileSize < expected)
  {
    msg << "the file is truncated: " << fileSize << " bytes, expected " << expected << " ("
        << headerSize << " header + " << payloadSize << " samples)";
    return msg.str();
  }
  if (fileSize > expected)
  {
    msg << "the file is larger than expected: " << fileSize << " bytes, expected " << expected
        << " (" << headerSize << " header + " << payloadSize
        << " samples); check the dimensions, scalar type and components";
    return msg.str();
  }
  return std::string();
}

//------------------------------------------------------------------------------
// Headerless raw files.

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

//------------------------------------------------------------------------------
// sisl BCC lattice files.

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

//------------------------------------------------------------------------------
// File access shared by the readers and writers.

/**
 * What a file that is not a regular file is ("a FIFO (named pipe)", "a
 * character device", "a directory", ...), from its stat mode.
 */
inline std::string SpecialFileKind(mode_t mode)
{
  if (S_ISDIR(mode))
  {
    return "a directory";
  }
  if (S_ISFIFO(mode))
  {
    return "a FIFO (named pipe)";
  }
  if (S_ISCHR(mode))
  {
    return "a character device";
  }
  if (S_ISBLK(mode))
  {
    return "a block device";
  }
  if (S_ISSOCK(mode))
  {
    return "a socket";
  }
  return "not a regular file";
}

/**
 * Why `path` cannot be read as a file, "" for a regular file, without opening
 * it (opening a FIFO blocks): "no such file" (`missing` set), "it is a FIFO
 * (named pipe), not a regular file", "Too many levels of symbolic links", ...
 */
inline std::string IrregularFileReason(const std::string& path, bool* missing = nullptr)
{
  struct stat info;
  if (missing)
  {
    *missing = false;
  }
  if (::stat(path.c_str(), &info) != 0)
  {
    const int code = errno;
    if (code == ENOENT || code == ENOTDIR)
    {
      if (missing)
      {
        *missing = true;
      }
      return "no such file";
    }
    return std::generic_category().message(code);
  }
  if (S_ISREG(info.st_mode))
  {
    return std::string();
  }
  return "it is " + SpecialFileKind(info.st_mode) + ", not a regular file";
}

/**
 * Reads a small regular file whole (at most `maxBytes` + 1 bytes, so a longer
 * one is seen as such). The file is opened without blocking and checked to be
 * a regular file before anything is read: a FIFO or a device is refused, never
 * waited on. Returns the reason of a failure ("" on success); `missing` says
 * that the file does not exist.
 */
inline std::string ReadRegularFile(
  const std::string& path, std::size_t maxBytes, std::string& text, bool& missing)
{
  text.clear();
  const std::string why = IrregularFileReason(path, &missing);
  if (!why.empty())
  {
    return why;
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0)
  {
    missing = errno == ENOENT;
    return missing ? std::string("no such file") : std::generic_category().message(errno);
  }
  struct stat info;
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode))
  {
    ::close(fd);
    return "it is " + SpecialFileKind(info.st_mode) + ", not a regular file";
  }
  text.resize(maxBytes + 1);
  std::size_t got = 0;
  while (got < text.size())
  {
    const ssize_t n = ::read(fd, &text[got], text.size() - got);
    if (n < 0 && errno == EINTR)
    {
      continue;
    }
    if (n < 0)
    {
      const std::string reason = std::generic_category().message(errno);
      ::close(fd);
      text.clear();
      return reason;
    }
    if (n == 0)
    {
      break;
    }
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  text.resize(got);
  return std::string();
}

/** Size of a regular file; an error for a missing file, a directory, a FIFO or a device. */
inline std::string GetFileSize(const std::string& path, std::uint64_t& size)
{
  if (path.empty())
  {
    return "no file name was given";
  }
  const std::string why = IrregularFileReason(path);
  if (!why.empty())
  {
    return "cannot open '" + path + "': " + why;
  }
  struct stat info;
  if (::stat(path.c_str(), &info) != 0)
  {
    return "cannot open '" + path + "': " + std::generic_category().message(errno);
  }
  size = static_cast<std::uint64_t>(info.st_size);
  return std::string();
}

/**
 * A read-only, memory-mapped view of the first bytes of a regular file: pages
 * are read when first touched and can be released again (Release), so a check
 * that scans a large payload once holds little of it in memory.
 */
class MappedFile
{
public:
  MappedFile() = default;
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  ~MappedFile()
  {
    if (this->Data)
    {
      ::munmap(this->Data, this->Size);
    }
  }
  /** Maps at most `limit` bytes of `path` (a regular file); the reason of a failure. */
  std::string Open(const std::string& path, std::uint64_t limit)
  {
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0)
    {
      return "cannot open '" + path + "': " + std::generic_category().message(errno);
    }
    struct stat info;
    if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode))
    {
      ::close(fd);
      return "'" + path + "' is not a regular file";
    }
    this->Size = static_cast<std::size_t>(
      std::min<std::uint64_t>(static_cast<std::uint64_t>(info.st_size), limit));
    if (this->Size > 0)
    {
      void* map = ::mmap(nullptr, this->Size, PROT_READ, MAP_PRIVATE, fd, 0);
      if (map == MAP_FAILED)
      {
        const std::string reason = std::generic_category().message(errno);
        ::close(fd);
        this->Size = 0;
        return "cannot map '" + path + "': " + reason;
      }
      this->Data = static_cast<char*>(map);
    }
    ::close(fd);
    return std::string();
  }
  std::string_view View() const { return std::string_view(this->Data, this->Size); }
  /** Drops the whole pages inside [begin, end) of the view from memory (they stay readable). */
  void Release(const char* begin, const char* end) const
  {
    if (!this->Data || begin >= end)
    {
      return;
    }
    const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
    const auto first = (reinterpret_cast<std::uintptr_t>(begin) + page - 1) / page * page;
    const auto last = reinterpret_cast<std::uintptr_t>(end) / page * page;
    if (first < last)
    {
      ::madvise(reinterpret_cast<void*>(first), last - first, MADV_DONTNEED);
    }
  }

private:
  char* Data = nullptr;
  std::size_t Size = 0;
};

/** A file opened for reading blocks at absolute offsets. */
class BlockReader
{
public:
  std::string Open(const std::string& path)
  {
    this->Path = path;
    this->Stream.open(path, std::ios::in | std::ios::binary);
    if (!this->Stream)
    {
      return "cannot open '" + path + "' for reading";
    }
    return std::string();
  }
  /** Reads `size` bytes at absolute `offset` into `destination`. */
  std::string Read(std::uint64_t offset, std::uint64_t size, void* destination)
  {
    this->Stream.seekg(static_cast<std::streamoff>(offset), std::ios::beg);
    this->Stream.read(static_cast<char*>(destination), static_cast<std::streamsize>(size));
    if (!this->Stream || static_cast<std::uint64_t>(this->Stream.gcount()) != size)
    {
      std::ostringstream msg;
      msg << "reading " << size << " bytes at offset " << offset << " of '" << this->Path
          << "' failed (file changed or truncated?)";
      return msg.str();
    }
    return std::string();
  }

private:
  std::string Path;
  std::ifstream Stream;
};

/**
 * `path` with symbolic links followed, up to 40 of them (a dangling link
 * gives its target): a write through a link replaces the file it points to
 * and keeps the link.
 */
inline std::string FollowLinks(const std::string& path)
{
  std::filesystem::path current(path);
  std::error_code error;
  for (int hops = 0; hops < 40 && std::filesystem::is_symlink(current, error); ++hops)
  {
    const std::filesystem::path target = std::filesystem::read_symlink(current, error);
    if (error)
    {
      break;
    }
    current = target.is_absolute() ? target : current.parent_path() / target;
  }
  return current.string();
}

/**
 * Writes a file through a temporary file next to it ("<name>.partial") that
 * replaces the target only when Commit() succeeds; the temporary file is
 * removed otherwise, so a failed write never leaves a half-written file.
 * A target that is a symbolic link is written through: the file it points
 * to is replaced, the link stays (FollowLinks).
 */
class AtomicFileWriter
{
public:
  AtomicFileWriter() = default;
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  ~AtomicFileWriter() { this->Discard(); }

  std::string Open(const std::string& path)
  {
    if (path.empty())
    {
      return "no file name was given";
    }
    this->Path = FollowLinks(path);
    this->TemporaryPath = this->Path + ".partial";
    this->Written = 0;
    this->Stream.open(this->TemporaryPath, std::ios::out | std::ios::binary | std::ios::trunc);
    if (!this->Stream)
    {
      return "cannot create '" + this->TemporaryPath + "': " +
        std::generic_category().message(errno);
    }
    this->IsOpen = true;
    return std::string();
  }
  std::string Write(const void* data, std::uint64_t size)
  {
    this->Stream.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    this->Written += size;
    if (!this->Stream)
    {
      return "writing to '" + this->TemporaryPath + "' failed (disk full?)";
    }
    return std::string();
  }
  /** Bytes written so far (the size the file will have). */
  std::uint64_t BytesWritten() const { return this->Written; }
  /** Flushes, closes and renames the temporary file onto the target. */
  std::string Commit()
  {
    this->Stream.close();
    if (!this->Stream)
    {
      this->Discard();
      return "closing '" + this->TemporaryPath + "' failed";
    }
    if (std::rename(this->TemporaryPath.c_str(), this->Path.c_str()) != 0)
    {
      const std::string reason = std::generic_category().message(errno);
      this->Discard();
      return "cannot rename '" + this->TemporaryPath + "' to '" + this->Path + "': " + reason;
    }
    this->IsOpen = false;
    return std::string();
  }
  /** Drops the temporary file (a no-op after Commit). */
  void Discard()
  {
    if (this->IsOpen)
    {
      this->Stream.close();
      std::remove(this->TemporaryPath.c_str());
      this->IsOpen = false;
    }
  }

private:
  std::string Path;
  std::string TemporaryPath;
  std::ofstream Stream;
  bool IsOpen = false;
  std::uint64_t Written = 0;
};

} // namespace io
} // namespace bcc

#endif
