/**
 * @class   vtkBCCSislWriter
 * @brief   writes a BCC volume as a binary BCC lattice file of the sisl library
 *
 * Writes a single-component BCC volume in the format that sisl's
 * body_centered_cubic::dump_to_stream writes (github.com/jjh13/sisl,
 * include/sisl/lattice/3d/body_centered_cubic.hpp and
 * include/sisl/memory/array.hpp; layout in bccSislFormat.h). Storage
 * dimensions (n0, n1, n2) become sisl's lattice extent
 * (nx, ny, nz) = (2 n0 - 1, 2 n1 - 1, n2 - 1), whose array dimensions are
 * exactly (n0, n1, n2): no padding. Sample (i, j, k) is sisl site
 * (2i + p, 2j + p, k), p = k mod 2.
 *
 * The samples are written in the input's scalar type, which the file does
 * not record: a reader must be told the type (sisl: its template parameter;
 * vtkBCCSislReader: DataScalarType, or its inference from the file size,
 * which gives signed char, short, float or double for 1, 2, 4 and 8 bytes).
 * Spacing and origin are not stored. DataByteOrder defaults to little-endian
 * (what sisl writes on x86); a big-endian file has the signature bytes
 * "BBCC".
 *
 * @sa vtkBCCSislReader vtkBCCVolumeWriter
 */
#ifndef vtkBCCSislWriter_h
#define vtkBCCSislWriter_h

#include "vtkBCCIOModule.h"      // For export macro
#include "vtkBCCRawReader.h"     // For the byte-order values
#include "vtkBCCVolumeWriter.h"

#ifndef __VTK_WRAP__
#include "bccSislFormat.h" // For SislHeader
#endif

class VTKBCCIO_EXPORT vtkBCCSislWriter : public vtkBCCVolumeWriter
{
public:
  static vtkBCCSislWriter* New();
  vtkTypeMacro(vtkBCCSislWriter, vtkBCCVolumeWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Byte order of the file (default little-endian); same values as
   * vtkBCCRawReader's DataByteOrder.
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
  vtkBCCSislWriter();
  ~vtkBCCSislWriter() override;

#ifndef __VTK_WRAP__
  std::string WriteSamples(
    vtkBCCImageData* input, vtkDataArray* scalars, bcc::io::AtomicFileWriter& file) override;
  double EstimateWorkBytes(vtkBCCImageData* input, vtkDataArray* scalars) override;
  void DescribeSidecar(
    vtkBCCImageData* input, vtkDataArray* scalars, bcc::sidecar::Sidecar& sidecar) override;
#endif

  int DataByteOrder = vtkBCCRawReader::BYTE_ORDER_LITTLE_ENDIAN;

private:
  vtkBCCSislWriter(const vtkBCCSislWriter&) = delete;
  void operator=(const vtkBCCSislWriter&) = delete;
};

#endif
