/**
 * @class   vtkBCCSislReader
 * @brief   reads the binary BCC lattice files of the sisl library
 *
 * sisl (github.com/jjh13/sisl; include/sisl/lattice/3d/body_centered_cubic.hpp
 * and include/sisl/memory/array.hpp) stores a BCC lattice as a 32-byte header
 * (signature 'BBCC', the inclusive integer extent nx, ny, nz of the sites,
 * array signature 0x53534c41, array dimensions) followed by the samples; see
 * bccFileFormats.h for the exact layout. sisl writes its host's byte order;
 * the signature tells which, and a big-endian file is swapped.
 *
 * sisl site (x, y, z) becomes storage sample (i, j, k) = ((x - z%2)/2,
 * (y - z%2)/2, z) of the output, whose dimensions are sisl's array
 * dimensions (ceil((nx+1)/2), ceil((ny+1)/2), nz+1). With the default
 * DataSpacing (2, 2, 1) and DataOrigin 0 each sample sits at sisl's integer
 * site coordinates.
 *
 * Padding: when nx (or ny) is even, sisl's box [0, nx] holds one site fewer
 * per row in the odd planes than in the even ones, but its array still
 * stores a full row; the last entry, at x = nx + 1 just outside sisl's box,
 * is never written by sisl and holds T() = 0. The reader keeps these entries
 * as ordinary samples (the output is a box of samples) and warns once per
 * file; GetNumberOfPaddingSamples() says how many there are. The output is
 * then one half-cell larger than sisl's box along x (y) on the odd planes.
 *
 * The element type is not recorded in the file (sisl's examples use float,
 * its tests char). DataScalarType INFER_FROM_FILE_SIZE (the default) infers
 * it from the payload size per sample, 4 bytes float and 8 double, with a
 * warning naming the type and how to set it; 1- and 2-byte samples are an
 * error without a type (their signedness cannot be inferred). Any supported
 * type can be set explicitly (then the file size must match it exactly).
 *
 * Sidecar: the file records neither the element type nor the geometry. The
 * suite's writers (vtkBCCSislWriter, vtkbcc.io.write, the CLI, ParaView's
 * writer) put them in `<file>.json` ("vtkbcc-sisl": scalar_type, spacing,
 * origin of the first sample, array_name, file_size); with UseSidecar (the
 * default) the reader applies it, in place of DataScalarType, DataSpacing,
 * DataOrigin and ScalarArrayName, so a volume comes back with the geometry it
 * was written with. A sidecar that does not fit the file (its file_size or
 * its element type) is an error; without a sidecar (a file from
 * sisl itself) the settings above apply.
 *
 * Bad signatures, array dimensions that disagree with the extent, negative
 * or overflowing sizes, and a file size that does not match are errors with
 * an empty output.
 *
 * @sa vtkBCCSislWriter vtkBCCVolumeReader vtkBCCRawReader
 */
#ifndef vtkBCCSislReader_h
#define vtkBCCSislReader_h

#include "vtkBCCIOModule.h"      // For export macro
#include "vtkBCCVolumeReader.h"

#ifndef __VTK_WRAP__
#include "bccSislFormat.h" // For SislHeader
#endif

#include <string> // For the last warned file

class VTKBCCIO_EXPORT vtkBCCSislReader : public vtkBCCVolumeReader
{
public:
  static vtkBCCSislReader* New();
  vtkTypeMacro(vtkBCCSislReader, vtkBCCVolumeReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * DataScalarType value that infers the type from the file size.
   */
  static constexpr int INFER_FROM_FILE_SIZE = -1;

  /**
   * 1 when the file starts with sisl's lattice signature (either byte order).
   */
  int CanReadFile(const char* fileName) override;

  ///@{
  /**
   * Type of the stored samples (default INFER_FROM_FILE_SIZE).
   */
  vtkSetMacro(DataScalarType, int);
  vtkGetMacro(DataScalarType, int);
  void SetDataScalarTypeToInferFromFileSize() { this->SetDataScalarType(INFER_FROM_FILE_SIZE); }
  void SetDataScalarTypeToSignedChar() { this->SetDataScalarType(VTK_SIGNED_CHAR); }
  void SetDataScalarTypeToUnsignedChar() { this->SetDataScalarType(VTK_UNSIGNED_CHAR); }
  void SetDataScalarTypeToShort() { this->SetDataScalarType(VTK_SHORT); }
  void SetDataScalarTypeToUnsignedShort() { this->SetDataScalarType(VTK_UNSIGNED_SHORT); }
  void SetDataScalarTypeToInt() { this->SetDataScalarType(VTK_INT); }
  void SetDataScalarTypeToUnsignedInt() { this->SetDataScalarType(VTK_UNSIGNED_INT); }
  void SetDataScalarTypeToFloat() { this->SetDataScalarType(VTK_FLOAT); }
  void SetDataScalarTypeToDouble() { this->SetDataScalarType(VTK_DOUBLE); }
  ///@}

  ///@{
  /**
   * What the last successful description of the file found: sisl's lattice
   * extent (nx, ny, nz), the scalar type read (after inference) and the
   * number of padding samples (see the class documentation).
   */
  vtkGetVector3Macro(LatticeExtent, int);
  vtkGetMacro(FileScalarType, int);
  vtkGetMacro(NumberOfPaddingSamples, vtkIdType);
  ///@}

protected:
  vtkBCCSislReader();
  ~vtkBCCSislReader() override;

#ifndef __VTK_WRAP__
  const char* GetSidecarFormat() override;
  std::string DescribeFile(FileDescription& description) override;
  std::string ReadSamples(
    const FileDescription& description, const int extent[6], unsigned char* storage) override;
#endif

  int DataScalarType = INFER_FROM_FILE_SIZE;
  int LatticeExtent[3] = { 0, 0, 0 };
  int FileScalarType = 0;
  vtkIdType NumberOfPaddingSamples = 0;

private:
  vtkBCCSislReader(const vtkBCCSislReader&) = delete;
  void operator=(const vtkBCCSislReader&) = delete;

  std::string PaddingWarnedFile; // the padding warning is given once per file
  std::string InferenceWarnedFile; // the inferred-type warning is given once per file
};

#endif
