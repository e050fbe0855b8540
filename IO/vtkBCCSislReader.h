/**
 * @class   vtkBCCSislReader
 * @brief   reads the binary BCC lattice files of the sisl library
 *
 * sisl (github.com/jjh13/sisl; include/sisl/lattice/3d/body_centered_cubic.hpp
 * and include/sisl/memory/array.hpp) stores a BCC lattice as a 32-byte header
 * (signature 'BBCC', the inclusive extent nx, ny, nz of the sites, the array
 * signature and dimensions) followed by the samples in its host's byte order;
 * bccSislFormat.h has the layout, and a big-endian file is swapped. sisl site
 * (x, y, z) becomes storage sample ((x - z%2)/2, (y - z%2)/2, z); with the
 * default DataSpacing (2, 2, 1) and DataOrigin 0 each sample sits at sisl's
 * integer site coordinates. With nx (or ny) even, the never-written last
 * entry of each odd row is kept as a sample, with a warning
 * (GetNumberOfPaddingSamples()).
 *
 * The file records neither the element type nor the geometry: the sidecar
 * `<file>.json` that the suite's writers put beside it supplies both
 * (UseSidecar, default on); without one, DataScalarType INFER_FROM_FILE_SIZE
 * (default) infers float or double from the payload size, with a warning.
 * Malformed headers and sizes are errors with an empty output.
 * docs/formats.md, section `.sisl`, has the rules in full.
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
