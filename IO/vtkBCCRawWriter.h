/**
 * @class   vtkBCCRawWriter
 * @brief   writes a BCC volume as a headerless raw file
 *
 * Writes the active point scalars of a BCC volume, all components, with no
 * header, in the plane order Layout and the byte order DataByteOrder; the
 * values are those of vtkBCCRawReader (INTERLEAVED_PLANES or
 * SEPARATE_COSETS; BYTE_ORDER_LITTLE_ENDIAN or BYTE_ORDER_BIG_ENDIAN).
 * Reading the file back with vtkBCCRawReader and the same dimensions, scalar
 * type, components, layout and byte order gives the samples back exactly.
 *
 * @sa vtkBCCRawReader vtkBCCVolumeWriter
 */
#ifndef vtkBCCRawWriter_h
#define vtkBCCRawWriter_h

#include "vtkBCCIOModule.h"      // For export macro
#include "vtkBCCRawReader.h"     // For the layout and byte-order values
#include "vtkBCCVolumeWriter.h"

class VTKBCCIO_EXPORT vtkBCCRawWriter : public vtkBCCVolumeWriter
{
public:
  static vtkBCCRawWriter* New();
  vtkTypeMacro(vtkBCCRawWriter, vtkBCCVolumeWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Order of the planes in the file (default INTERLEAVED_PLANES).
   */
  vtkSetClampMacro(
    Layout, int, vtkBCCRawReader::INTERLEAVED_PLANES, vtkBCCRawReader::SEPARATE_COSETS);
  vtkGetMacro(Layout, int);
  void SetLayoutToInterleavedPlanes() { this->SetLayout(vtkBCCRawReader::INTERLEAVED_PLANES); }
  void SetLayoutToSeparateCosets() { this->SetLayout(vtkBCCRawReader::SEPARATE_COSETS); }
  ///@}

  ///@{
  /**
   * Byte order of the file (default little-endian).
   */
  vtkSetClampMacro(DataByteOrder, int, vtkBCCRawReader::BYTE_ORDER_LITTLE_ENDIAN,
    vtkBCCRawReader::BYTE_ORDER_BIG_ENDIAN);
  vtkGetMacro(DataByteOrder, int);
  void SetDataByteOrderToLittleEndian()
  {
    this->SetDataByteOrder(vtkBCCRawReader::BYTE_ORDER_LITTLE_ENDIAN);
  }
  void SetDataByteOrderToBigEndian()
  {
    this->SetDataByteOrder(vtkBCCRawReader::BYTE_ORDER_BIG_ENDIAN);
  }
  ///@}

protected:
  vtkBCCRawWriter();
  ~vtkBCCRawWriter() override;

#ifndef __VTK_WRAP__
  std::string WriteSamples(
    vtkBCCImageData* input, vtkDataArray* scalars, bcc::io::AtomicFileWriter& file) override;
  double EstimateWorkBytes(vtkBCCImageData* input, vtkDataArray* scalars) override;
  void DescribeSidecar(
    vtkBCCImageData* input, vtkDataArray* scalars, bcc::sidecar::Sidecar& sidecar) override;
#endif

  int Layout = vtkBCCRawReader::INTERLEAVED_PLANES;
  int DataByteOrder = vtkBCCRawReader::BYTE_ORDER_LITTLE_ENDIAN;

private:
  vtkBCCRawWriter(const vtkBCCRawWriter&) = delete;
  void operator=(const vtkBCCRawWriter&) = delete;
};

#endif
