/**
 * @class   vtkBCCVolumeReader
 * @brief   superclass of the suite's BCC volume file readers
 *
 * Holds what every BCC file reader shares: the file name, the geometry the
 * file does not record (DataSpacing, DataOrigin), the scalar array's name and
 * the pipeline passes. A subclass describes and validates the file
 * (DescribeFile) and fills the samples (ReadSamples) with the VTK-free
 * helpers of IO/Formats (size checks, block reads, byte swapping).
 *
 * The output is a vtkBCCImageData of whole extent [0, n0-1] x [0, n1-1] x
 * [0, n2-1], sample (i, j, k) at DataOrigin + ((i + p/2) sx, (j + p/2) sy,
 * k sz), p = k mod 2. A piece request (CAN_PRODUCE_SUB_EXTENT) reads only the
 * piece's extent and its ghost planes, keeping the absolute extent. Any
 * problem is a vtkErrorMacro, an empty output and an error code
 * (GetErrorCode(); IO/README.md lists them). With UseSidecar (default on) the
 * JSON sidecar `<FileName>.json` (bccSidecar.h) replaces the reader's
 * settings; a sidecar that does not fit the file is an error, never ignored,
 * and ReadOptions override its keys through the same parser
 * (docs/formats.md, "Sidecars").
 *
 * @sa vtkBCCRawReader vtkBCCSislReader bccFileAccess.h
 */
#ifndef vtkBCCVolumeReader_h
#define vtkBCCVolumeReader_h

#include "vtkBCCIOModule.h"      // For export macro
#include "vtkBCCImageAlgorithm.h"

#ifndef __VTK_WRAP__
#include "bccFileAccess.h" // For VolumeShape
#include "bccSidecar.h"      // For Sidecar
#include <string>           // For error messages
#include <vector>           // For the Cartesian grid record
#endif

class VTKBCCIO_EXPORT vtkBCCVolumeReader : public vtkBCCImageAlgorithm
{
public:
  vtkTypeMacro(vtkBCCVolumeReader, vtkBCCImageAlgorithm);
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
   * Spacing (sx, sy, sz) and origin of the output; neither is stored in the
   * files. See the subclasses for their defaults.
   */
  vtkSetVector3Macro(DataSpacing, double);
  vtkGetVector3Macro(DataSpacing, double);
  vtkSetVector3Macro(DataOrigin, double);
  vtkGetVector3Macro(DataOrigin, double);
  ///@}

  ///@{
  /**
   * Name of the output's scalar array (default "Scalars").
   */
  vtkSetStringMacro(ScalarArrayName);
  vtkGetStringMacro(ScalarArrayName);
  ///@}

  /**
   * Bytes per component of a scalar type the readers support (the signed,
   * unsigned and plain chars, 16-, 32- and 64-bit integers, float, double);
   * 0 for any other type.
   */
  static int GetElementSizeOfScalarType(int type);

  ///@{
  /**
   * Read options: a JSON object of sidecar keys (e.g. {"spacing": [1, 1, 0.5]};
   * raw: lattice, dims, scalar_type, components, byte_order, header_size,
   * layout, spacing, origin, array_name; sisl: scalar_type, spacing, origin,
   * array_name) that replace the sidecar's values or, without a sidecar,
   * describe the file as its sidecar would. Parsed and validated by the
   * sidecar's parser (bccSidecar.h), so options and sidecars follow one rule
   * set; an invalid option is an error (vtkErrorCode::UserError). Default
   * none (nullptr or "").
   */
  vtkSetStringMacro(ReadOptions);
  vtkGetStringMacro(ReadOptions);
  ///@}

  ///@{
  /**
   * Whether `<FileName>.json` is applied when it is there (default on).
   */
  vtkSetMacro(UseSidecar, vtkTypeBool);
  vtkGetMacro(UseSidecar, vtkTypeBool);
  vtkBooleanMacro(UseSidecar, vtkTypeBool);
  ///@}

  /**
   * Whether this reader can read `fileName`, judged by its content (and, for
   * headerless raw files, by the sidecar beside it): 1 or 0.
   */
  virtual int CanReadFile(const char* fileName) = 0;

protected:
  vtkBCCVolumeReader();
  ~vtkBCCVolumeReader() override;

#ifndef __VTK_WRAP__
  /**
   * What a file holds, as DescribeFile() found it.
   */
  struct FileDescription
  {
    bcc::io::VolumeShape Shape; // storage dimensions, components, element size
    int ScalarType = 0;         // VTK type of the components
    bool SwapBytes = false;     // file byte order differs from the host's
    double Spacing[3] = { 1.0, 1.0, 0.5 }; // the output's geometry (settings or sidecar)
    double Origin[3] = { 0.0, 0.0, 0.0 };
    std::string ArrayName;
    std::uint64_t HeaderSize = 0; // bytes before the samples (raw)
    int Layout = 0;               // plane layout (raw: vtkBCCRawReader::LayoutType)
    unsigned long ErrorCode = 0; // vtkErrorCode of a failed DescribeFile (0: FileFormatError)
    std::vector<double> CartesianGrid; // the BCCCartesianGrid record of the sidecar (or empty)
  };

  /**
   * Starts a description from the reader's settings and, with UseSidecar,
   * reads the sidecar of FileName into `sidecar`. Returns false on an
   * unreadable or invalid sidecar (`error` says why); `found` tells whether
   * a sidecar was there. The caller checks it against the file with
   * CheckSidecarFits.
   */
  bool StartDescription(FileDescription& description, bcc::sidecar::Sidecar& sidecar, bool& found,
    std::string& error);

  /** The sidecar format of the subclass's files (bcc::sidecar::RawFormat or SislFormat). */
  virtual const char* GetSidecarFormat() = 0;

  /** The VTK scalar type of a sidecar type name (int8 ... float64); 0 when unknown. */
  static int ScalarTypeOfName(const std::string& name);

  /**
   * Why a sidecar whose contents need `describedBytes` bytes of file does not
   * fit the file (of `fileSize` bytes): a recorded file_size that is not the
   * file's, or a described size that is not; "" when it fits. A sidecar that
   * disagrees with its file is an error, never reinterpreted or ignored.
   */
  std::string CheckSidecarFits(
    const bcc::sidecar::Sidecar& sidecar, std::uint64_t describedBytes, std::uint64_t fileSize);

  /**
   * Validates the file FileName and describes it; returns an error message
   * (empty on success).
   */
  virtual std::string DescribeFile(FileDescription& description) = 0;

  /**
   * Fills `storage` (the output's scalars: the samples of the storage box
   * `extent`, inclusive and inside the file's dimensions, x fastest, then y,
   * then k, the components of a sample contiguous) from the file described
   * by `description`, in file byte order; reports progress. Returns an error
   * message (empty on success).
   */
  virtual std::string ReadSamples(
    const FileDescription& description, const int extent[6], unsigned char* storage) = 0;
#endif

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName = nullptr;
  double DataSpacing[3] = { 1.0, 1.0, 0.5 };
  double DataOrigin[3] = { 0.0, 0.0, 0.0 };
  char* ScalarArrayName = nullptr;
  vtkTypeBool UseSidecar = 1;
  char* ReadOptions = nullptr;

private:
  vtkBCCVolumeReader(const vtkBCCVolumeReader&) = delete;
  void operator=(const vtkBCCVolumeReader&) = delete;

  // Reports `error` for the current file and empties the output.
  int Fail(const std::string& error, vtkInformationVector* outputVector, unsigned long code);
  // The error code of a failed DescribeFile (the file's existence first).
  unsigned long DescribeErrorCode(const FileDescription& description);
};

#endif
