/**
 * @file vtkBCCInflater.h
 * @brief Private helper of BCC::IO: the decompressor that the VTK-free
 *        pre-checks of bccImageFileChecks.h take from their caller, on VTK's
 *        zlib (gzip and zlib streams) and lzma (xz streams).
 *
 * It inflates into a small buffer it reuses and only counts the bytes, and it
 * stops one byte past the limit, so a small file that claims a huge volume is
 * refused without inflating it.
 */
#ifndef vtkBCCInflater_h
#define vtkBCCInflater_h

#include "bccImageFileChecks.h" // For Inflater, Compression

#include "vtk_lzma.h"
#include "vtk_zlib.h"

#include <algorithm>
#include <string>
#include <vector>

namespace bcc
{
namespace files
{
/**
 * Decompresses `n` bytes at `data` (gzip, zlib or xz), producing at most
 * `limit` bytes; when `output` is given, the bytes produced are appended to it.
 * The bcc::files::Inflater contract: "" on success, "truncated" when the input
 * ends before the stream does, another reason for a corrupt stream or for
 * bytes after its end (a second gzip member, trailing data: exactly one stream
 * is a payload).
 */
inline std::string InflateStream(Compression method, const unsigned char* data, std::size_t n,
  std::uint64_t limit, std::uint64_t& produced, std::string* output = nullptr)
{
  produced = 0;
  std::vector<unsigned char> chunk(1 << 16);
  if (method == Compression::Gzip || method == Compression::Zlib)
  {
    z_stream stream{};
    if (inflateInit2(&stream, method == Compression::Gzip ? 16 + MAX_WBITS : MAX_WBITS) != Z_OK)
    {
      return "cannot initialise zlib";
    }
    stream.next_in = const_cast<unsigned char*>(data);
    stream.avail_in = static_cast<uInt>(std::min<std::size_t>(n, 0xffffffffu));
    std::string error;
    while (produced < limit)
    {
      stream.next_out = chunk.data();
      stream.avail_out = static_cast<uInt>(chunk.size());
      const int status = inflate(&stream, Z_NO_FLUSH);
      const std::uint64_t got = chunk.size() - stream.avail_out;
      if (output)
      {
        output->append(reinterpret_cast<const char*>(chunk.data()),
          static_cast<std::size_t>(std::min<std::uint64_t>(got, limit - produced)));
      }
      produced += got;
      if (status == Z_STREAM_END)
      {
        // One stream, nothing after it: a second gzip member or trailing bytes would be
        // ignored by a reader that stops at the first stream's end.
        if (stream.avail_in > 0)
        {
          const bool member = method == Compression::Gzip && stream.avail_in >= 2 &&
            stream.next_in[0] == 0x1f && stream.next_in[1] == 0x8b;
          error = std::to_string(stream.avail_in) + " bytes follow the end of the stream" +
            (member ? std::string(" (a second gzip member)") : std::string(" (trailing data)"));
        }
        break;
      }
      if (status == Z_BUF_ERROR || (status == Z_OK && stream.avail_in == 0 && got == 0))
      {
        error = "truncated";
        break;
      }
      if (status != Z_OK)
      {
        error = stream.msg ? stream.msg : "inflate failed";
        break;
      }
    }
    inflateEnd(&stream);
    produced = std::min(produced, limit);
    return error;
  }
  if (method == Compression::Lzma)
  {
    lzma_stream stream = LZMA_STREAM_INIT;
    if (lzma_stream_decoder(&stream, UINT64_MAX, 0) != LZMA_OK)
    {
      return "cannot initialise lzma";
    }
    stream.next_in = data;
    stream.avail_in = n;
    std::string error;
    while (produced < limit)
    {
      stream.next_out = chunk.data();
      stream.avail_out = chunk.size();
      const lzma_ret status = lzma_code(&stream, stream.avail_in ? LZMA_RUN : LZMA_FINISH);
      const std::uint64_t got = chunk.size() - stream.avail_out;
      if (output)
      {
        output->append(reinterpret_cast<const char*>(chunk.data()),
          static_cast<std::size_t>(std::min<std::uint64_t>(got, limit - produced)));
      }
      produced += got;
      if (status == LZMA_STREAM_END)
      {
        if (stream.avail_in > 0)
        {
          error = std::to_string(stream.avail_in) + " bytes follow the end of the stream (trailing data)";
        }
        break;
      }
      if (status == LZMA_BUF_ERROR || (status == LZMA_OK && stream.avail_in == 0 && got == 0))
      {
        error = "truncated";
        break;
      }
      if (status != LZMA_OK)
      {
        error = "lzma error " + std::to_string(static_cast<int>(status));
        break;
      }
    }
    lzma_end(&stream);
    produced = std::min(produced, limit);
    return error;
  }
  return std::string("no decompressor for ") + detail::CompressionName(method);
}

/** InflateStream as the bcc::files::Inflater of the pre-checks. */
inline Inflater CountingInflater()
{
  return [](Compression method, const unsigned char* data, std::size_t n, std::uint64_t limit,
           std::uint64_t& produced) { return InflateStream(method, data, n, limit, produced); };
}
}
}

#endif
