/**
 * @class   vtkBCCRawReader
 * @brief   reads a BCC volume from a headerless raw file
 *
 * The file holds the samples of an (n0, n1, n2) storage box (DataDimensions)
 * after HeaderSize bytes that are skipped. Each plane k is n0 x n1 samples,
 * x fastest, the NumberOfScalarComponents components of a sample contiguous,
 * in DataByteOrder. Layout: INTERLEAVED_PLANES (k = 0, 1, ..., n2-1, the
 * thesis's storage scheme, Mattausch 2003, eq. 1.9) or SEPARATE_COSETS (the
 * primary sub-lattice k = 0, 2, 4, ..., then the secondary k = 1, 3, 5, ...).
 * The output is a vtkBCCImageData with spacing DataSpacing (default
 * (1, 1, 0.5): a true BCC lattice of cube edge 1) and origin DataOrigin.
 *
 * The file size must be exactly HeaderSize plus the samples; anything else
 * (and a missing file, zero dimensions, an unsupported scalar type) is an
 * error with an empty output. With UseSidecar (default on) the sidecar
 * `<file>.json` that the suite's writers put beside the file ("vtkbcc-raw")
 * replaces all of the settings above, so ParaView opens such a file without
 * any property set; a sidecar that does not fit the file is an error
 * (docs/formats.md lists its keys).
 *
 * @sa vtkBCCRawWriter vtkBCCVolumeReader vtkBCCSislReader
 */
#ifndef vtkBCCRawReader_h
#define vtkBCCRawReader_h

#include "vtkBCCIOModule.h"      // For export macro
#include "vtkBCCVolumeReader.h"

#ifndef __VTK_WRAP__
#include "bccRawFormat.h" // For RawLayout
#endif

class VTKBCCIO_EXPORT vtkBCCRawReader : public vtkBCCVolumeReader
{
public:
  static vtkBCCRawReader* New();
  vtkTypeMacro(vtkBCCRawReader, vtkBCCVolumeReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum LayoutType
  {
    INTERLEAVED_PLANES = 0,
    SEPARATE_COSETS = 1
  };
  /**
   * Byte orders (the names LITTLE_ENDIAN / BIG_ENDIAN are macros of the C
   * library's <endian.h> and cannot be used).
   */
  enum ByteOrderType
  {
    BYTE_ORDER_LITTLE_ENDIAN = 0,
    BYTE_ORDER_BIG_ENDIAN = 1
  };

  ///@{
  /**
   * Storage dimensions (n0, n1, n2) of the volume; all must be positive
   * (default 0 0 0: must be set).
   */
  vtkSetVector3Macro(DataDimensions, int);
  vtkGetVector3Macro(DataDimensions, int);
  ///@}

  ///@{
  /**
   * Type of the stored components (default VTK_UNSIGNED_CHAR). Supported:
   * see vtkBCCVolumeReader::GetElementSizeOfScalarType().
   */
  vtkSetMacro(DataScalarType, int);
  vtkGetMacro(DataScalarType, int);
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
   * Components per sample (default 1).
   */
  vtkSetMacro(NumberOfScalarComponents, int);
  vtkGetMacro(NumberOfScalarComponents, int);
  ///@}

  ///@{
  /**
   * Byte order of the file (default BYTE_ORDER_LITTLE_ENDIAN).
   */
  vtkSetClampMacro(DataByteOrder, int, BYTE_ORDER_LITTLE_ENDIAN, BYTE_ORDER_BIG_ENDIAN);
  vtkGetMacro(DataByteOrder, int);
  void SetDataByteOrderToLittleEndian() { this->SetDataByteOrder(BYTE_ORDER_LITTLE_ENDIAN); }
  void SetDataByteOrderToBigEndian() { this->SetDataByteOrder(BYTE_ORDER_BIG_ENDIAN); }
  ///@}

  ///@{
  /**
   * Bytes skipped at the start of the file (default 0).
   */
  vtkSetClampMacro(HeaderSize, vtkIdType, 0, VTK_ID_MAX);
  vtkGetMacro(HeaderSize, vtkIdType);
  ///@}

  ///@{
  /**
   * Order of the planes in the file (default INTERLEAVED_PLANES).
   */
  vtkSetClampMacro(Layout, int, INTERLEAVED_PLANES, SEPARATE_COSETS);
  vtkGetMacro(Layout, int);
  void SetLayoutToInterleavedPlanes() { this->SetLayout(INTERLEAVED_PLANES); }
  void SetLayoutToSeparateCosets() { this->SetLayout(SEPARATE_COSETS); }
  ///@}

  /**
   * 1 when `<fileName>.json` is a raw sidecar ("format": "vtkbcc-raw"): a
   * headerless file says nothing about itself.
   */
  int CanReadFile(const char* fileName) override;

protected:
  vtkBCCRawReader();
  ~vtkBCCRawReader() override;

#ifndef __VTK_WRAP__
  const char* GetSidecarFormat() override;
  std::string DescribeFile(FileDescription& description) override;
  std::string ReadSamples(
    const FileDescription& description, const int extent[6], unsigned char* storage) override;
#endif

  int DataDimensions[3] = { 0, 0, 0 };
  int DataScalarType = VTK_UNSIGNED_CHAR;
  int NumberOfScalarComponents = 1;
  int DataByteOrder = BYTE_ORDER_LITTLE_ENDIAN;
  vtkIdType HeaderSize = 0;
  int Layout = INTERLEAVED_PLANES;

private:
  vtkBCCRawReader(const vtkBCCRawReader&) = delete;
  void operator=(const vtkBCCRawReader&) = delete;
};

#endif
