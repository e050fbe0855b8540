/**
 * @class   vtkBCCVolumeWriter
 * @brief   superclass of the suite's BCC volume file writers
 *
 * Takes a BCC volume (a vtkBCCImageData, or a vtkImageData carrying the
 * lattice description; a Cartesian one is refused with an error), checks
 * that it has active point scalars and that its extent starts on an even
 * plane (the formats have no origin, so their plane 0 is a primary plane),
 * then lets the subclass write the samples through a temporary file that
 * replaces FileName only when everything was written: a failed write never
 * leaves a half-written file and keeps an older file intact. Write() returns
 * 1 on success, 0 on failure (with GetErrorCode() set).
 *
 * The formats do not hold the geometry (sisl not the element type): with
 * WriteSidecar (default on) the writer first writes `<FileName>.json`
 * atomically (bccSidecar.h; docs/formats.md, "Sidecars"), so that the
 * suite's readers, vtkbcc.io and ParaView open the volume with its geometry.
 * Without it, a suite sidecar left beside FileName is removed, so that it
 * cannot be applied to the new file.
 *
 * Before it creates any file the writer checks its work space against the
 * memory budget (bcc::CheckMemoryBudget, vtkBCCAllocation.h): the subclass's
 * buffers (EstimateWorkBytes) and, for scalars in a non-standard memory
 * layout, the array-of-structs copy it writes from. A refusal names the bytes
 * and writes nothing.
 *
 * @sa vtkBCCRawWriter vtkBCCSislWriter vtkBCCVolumeReader
 */
#ifndef vtkBCCVolumeWriter_h
#define vtkBCCVolumeWriter_h

#include "vtkBCCIOModule.h"      // For export macro
#include "vtkWriter.h"

#include <string> // For GetMemoryBudgetRefusal

#ifndef __VTK_WRAP__
#include "bccFileAccess.h" // For AtomicFileWriter
#include "bccSidecar.h"      // For Sidecar
#endif

class vtkBCCImageData;
class vtkDataArray;

class VTKBCCIO_EXPORT vtkBCCVolumeWriter : public vtkWriter
{
public:
  vtkTypeMacro(vtkBCCVolumeWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Reports a failed allocation as an error and a failed request instead of
   * letting VTK's std::bad_alloc abort the process.
   */
  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo) override;

  /**
   * The memory budget's refusal (bcc::MemoryBudgetRefusal, vtkBCCAllocation.h)
   * of `bytes` of work space that writing `samples` samples takes for `what`,
   * suggesting `instead`, or an empty string when they fit: for the writers
   * vtkbcc.io drives outside this class (the stock XML and MetaImage writers).
   */
  static std::string GetMemoryBudgetRefusal(
    double bytes, const char* what, const char* instead, double samples);

  ///@{
  /**
   * The file to write.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Whether `<FileName>.json` is written (default on) or an old one removed.
   */
  vtkSetMacro(WriteSidecar, vtkTypeBool);
  vtkGetMacro(WriteSidecar, vtkTypeBool);
  vtkBooleanMacro(WriteSidecar, vtkTypeBool);
  ///@}

protected:
  vtkBCCVolumeWriter();
  ~vtkBCCVolumeWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

#ifndef __VTK_WRAP__
  /**
   * Writes the samples of `input` (its active scalars `scalars`, in the
   * standard memory layout: x fastest, then y, then k, in host byte order) to
   * `file`; returns an error message (empty on success). Reports progress.
   */
  virtual std::string WriteSamples(
    vtkBCCImageData* input, vtkDataArray* scalars, bcc::io::AtomicFileWriter& file) = 0;

  /**
   * The bytes of the buffers WriteSamples allocates for `input` (beyond the
   * copy of scalars in a non-standard layout, which the superclass counts).
   */
  virtual double EstimateWorkBytes(vtkBCCImageData* input, vtkDataArray* scalars) = 0;

  /**
   * Fills what the subclass's sidecar holds beyond the common keys (Format,
   * and for raw files dims, components, byte order, layout).
   */
  virtual void DescribeSidecar(
    vtkBCCImageData* input, vtkDataArray* scalars, bcc::sidecar::Sidecar& sidecar) = 0;
#endif

  char* FileName = nullptr;
  vtkTypeBool WriteSidecar = 1;

private:
  vtkBCCVolumeWriter(const vtkBCCVolumeWriter&) = delete;
  void operator=(const vtkBCCVolumeWriter&) = delete;
};

#endif
