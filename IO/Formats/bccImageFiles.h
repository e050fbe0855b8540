/**
 * bccImageFiles.h: the pre-checks of every image format the suite hands to a
 * stock VTK reader, by the format a file's content names
 * (bcc::files::SniffFile, CheckImageFile): NRRD (bccNrrdFormat.h), MetaImage
 * (bccMetaImageFormat.h) and VTK XML image data (bccVTIFormat.h). sisl files
 * are checked by their own reader (bccSislFormat.h).
 */
#ifndef bccImageFiles_h
#define bccImageFiles_h

#include "bccMetaImageFormat.h"
#include "bccNrrdFormat.h"
#include "bccVTIFormat.h"

namespace bcc
{
namespace files
{

/** Pre-checks `path` as the format `kind` names (sisl: nothing to do here, the sisl reader checks). */
inline CheckResult CheckImageFile(const std::string& path, FileKind kind,
  ImageFileDescription& description, const Inflater* inflater = nullptr)
{
  switch (kind)
  {
    case FileKind::Nrrd:
      return CheckNrrdFile(path, description, inflater);
    case FileKind::MetaImage:
      return CheckMetaImageFile(path, description, inflater);
    case FileKind::VTI:
      return CheckVTIFile(path, description, inflater);
    case FileKind::Sisl:
      description.Kind = FileKind::Sisl;
      return CheckResult{};
    default:
      return CheckResult{ Failure::FileFormat, "the content names no format the suite reads" };
  }
}

}
}

#endif
