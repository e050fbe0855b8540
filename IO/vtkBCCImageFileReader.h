/**
 * @class   vtkBCCImageFileReader
 * @brief   Reads NRRD, MetaImage, VTK XML image and sisl files safely: content
 *          sniffing, strict pre-checks, then the reader, then output checks.
 *
 * The protected path for C++ and ParaView users to the files the suite
 * otherwise hands to stock VTK readers (which crash, hang or read garbage on
 * hostile input). For FileName it (1) names the format by content
 * (bcc::files::SniffFile), whatever the extension; (2) runs that format's
 * VTK-free pre-check (bccImageFileChecks.h, the one rulebook of C++,
 * ParaView and vtkbcc.io.read), inflating compressed payloads to at most the
 * declared size + 1 byte; (3) only then reads it: NRRD decoded here,
 * MetaImage by vtkMetaImageReader, VTI by vtkXMLImageDataReader, sisl by
 * vtkBCCSislReader, a headerless file with a raw sidecar by vtkBCCRawReader
 * (BCC) or vtkImageReader2 (Cartesian); (4) checks the output's dimensions,
 * components, geometry and lattice description. A refusal is a
 * vtkErrorMacro naming the file and the reason, an empty output and an error
 * code (a volume over the memory budget VTKBCC_MEMORY_BUDGET is a
 * FileFormatError); it never crashes on a file. The output is a
 * vtkBCCImageData for a BCC volume, a plain vtkImageData otherwise; a piece
 * request is cut, ghost planes included, from the volume read whole.
 * docs/formats.md has the rules of each format.
 *
 * @sa vtkBCCSislReader vtkBCCRawReader bccImageFileChecks.h
 */
#ifndef vtkBCCImageFileReader_h
#define vtkBCCImageFileReader_h

#include "vtkBCCIOModule.h" // For export macro
#include "vtkBCCImageAlgorithm.h"

#include <cstdint> // For file sizes
#include <string>  // For the checked file

class VTKBCCIO_EXPORT vtkBCCImageFileReader : public vtkBCCImageAlgorithm
{
public:
  static vtkBCCImageFileReader* New();
  vtkTypeMacro(vtkBCCImageFileReader, vtkBCCImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The file to read.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Read options of a raw or sisl file: a JSON object of sidecar keys that
   * replace its sidecar's values or stand in for a missing sidecar
   * (vtkBCCVolumeReader::SetReadOptions; one parser for both). With read
   * options, a file whose content names no format is read as raw; the other
   * formats take none (an error). Default none.
   */
  vtkSetStringMacro(ReadOptions);
  vtkGetStringMacro(ReadOptions);
  ///@}

  /**
   * Whether the content of `fileName` names a format this reader reads
   * (1) or not (0). Content only: the extension does not count.
   */
  static int CanReadFile(const char* fileName);

  /**
   * The format the content of `fileName` names, without checking the file:
   * "sisl", "nrrd", "metaimage", "vti", "raw" (no format in the content but
   * a raw sidecar beside it), or "" (unknown, missing, or not a regular file:
   * a FIFO or a device is never opened).
   */
  static const char* SniffFileFormat(const char* fileName);

  /**
   * The largest decoded volume, in bytes, a read may allocate: the
   * VTKBCC_MEMORY_BUDGET environment variable, 4 GiB when it is unset.
   */
  static unsigned long long GetMemoryBudget();

  /**
   * The format the content of FileName names, after the last update:
   * "sisl", "nrrd", "metaimage", "vti", "raw", or "" when unknown.
   */
  const char* GetFileFormat();

protected:
  vtkBCCImageFileReader();
  ~vtkBCCImageFileReader() override;

  bool OutputIsBCC(int port) override;
  int RequestDataObject(vtkInformation* request, vtkInformationVector** inInfo,
    vtkInformationVector* outInfo) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName = nullptr;
  char* ReadOptions = nullptr;

private:
  vtkBCCImageFileReader(const vtkBCCImageFileReader&) = delete;
  void operator=(const vtkBCCImageFileReader&) = delete;

  struct Internals;
  Internals* Internal;

  // Sniffs and pre-checks FileName; false (with the error reported) on a refusal.
  bool CheckFile();
  // The sidecar check of a headerless raw file (its size, the memory budget).
  bool CheckRawFile(std::uint64_t fileSize);
  // Reports a refusal: error macro, error code, empty output.
  int Fail(unsigned long code, const std::string& reason, vtkInformationVector* outputVector);
};

#endif
