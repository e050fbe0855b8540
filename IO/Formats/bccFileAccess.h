/**
 * bccFileAccess.h: VTK-free bits shared by the suite's file readers and
 * writers (bccRawFormat.h, bccSislFormat.h, bccSidecar.h, the image-file
 * pre-checks): byte order and swapping, overflow-checked size arithmetic,
 * volume sizes against file sizes, and file access that never blocks (a FIFO,
 * device or directory is named, not opened), mapped and block reads, and the
 * atomic writer (a staged file moved over the target only when complete).
 *
 * Everything here works on byte buffers and sizes, checks every size product
 * for 64-bit overflow and reports problems as a readable error string (empty
 * on success). It is shared by the VTK readers/writers and by the fuzz
 * harness (Testing/Fuzz).
 */
#ifndef bccFileAccess_h
#define bccFileAccess_h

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
  /**
   * Flushes and closes the temporary file, so that a write the buffer held
   * back (a full disk) fails here; Commit() then only renames it.
   */
  std::string Close()
  {
    if (!this->IsOpen || !this->Stream.is_open())
    {
      return std::string();
    }
    this->Stream.close();
    if (!this->Stream)
    {
      this->Discard();
      return "writing to '" + this->TemporaryPath + "' failed (disk full?)";
    }
    return std::string();
  }
  /** Flushes, closes (Close) and renames the temporary file onto the target. */
  std::string Commit()
  {
    const std::string closed = this->Close();
    if (!closed.empty())
    {
      return closed;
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
      if (this->Stream.is_open())
      {
        this->Stream.close();
      }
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
