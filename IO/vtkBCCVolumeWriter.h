/**
 * @class   vtkBCCVolumeWriter
 * @brief   superclass of the suite's BCC volume file writers
 *
 * vtkBCCVolumeWriter takes a BCC volume (a vtkBCCImageData, or a
 * vtkImageData carrying the lattice description) and refuses a Cartesian
 * one with a clear error. It checks that the input has active point
 * scalars and that its extent starts on an even plane (the file formats
 * have no origin, so their plane 0 is always a primary plane), then lets the
 * subclass write the samples through a temporary file that replaces
 * FileName only when everything was written: a failed write never leaves a
 * half-written file (and keeps an older file of that name intact).
 *
 * Write() returns 1 on success, 0 on failure (with GetErrorCode() set).
 * Spacing and origin are not written: the readers take them as parameters.
 *
 * @sa vtkBCCRawWriter vtkBCCSislWriter vtkBCCVolumeReader
 */
#ifndef vtkBCCVolumeWriter_h
#define vtkBCCVolumeWriter_h

#include "vtkBCCIOModule.h"      // For export macro
#include "vtkWriter.h"

#ifndef __VTK_WRAP__
#include "bccFileFormats.h" // For AtomicFileWriter
#include <string>           // For error messages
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

  ///@{
  /**
   * The file to write.
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

protected:
  vtkBCCVolumeWriter();
  ~vtkBCCVolumeWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

#ifndef __VTK_WRAP__
  /**
   * Writes the samples of `input` (its active scalars `scalars`, x fastest,
   * then y, then k, in host byte order) to `file`; returns an error message
   * (empty on success). Reports progress.
   */
  virtual std::string WriteSamples(
    vtkBCCImageData* input, vtkDataArray* scalars, bcc::io::AtomicFileWriter& file) = 0;
#endif

  char* FileName = nullptr;

private:
  vtkBCCVolumeWriter(const vtkBCCVolumeWriter&) = delete;
  void operator=(const vtkBCCVolumeWriter&) = delete;
};

#endif
