/**
 * @class   vtkBCCImageAlgorithm
 * @brief   superclass of the suite's algorithms that produce or consume BCC volumes
 *
 * vtkImageAlgorithm has no RequestDataObject hook, so this class routes
 * REQUEST_DATA_OBJECT itself: each output port whose OutputIsBCC() returns
 * true gets a vtkBCCImageData, the others a plain vtkImageData. Inputs are
 * vtkImageData; GetBCCInput() turns a BCC input (a vtkBCCImageData or a plain
 * vtkImageData carrying the lattice description, as ParaView and the XML
 * reader deliver it) into a vtkBCCImageData view without copying samples,
 * and reports a clear error for a Cartesian one (bcc::GetBCCInput, the same
 * check for any algorithm, e.g. one whose output is not an image).
 *
 * It lives in BCC::DataModel, below both BCC::IO (the readers derive from it)
 * and BCC::Filters.
 */
#ifndef vtkBCCImageAlgorithm_h
#define vtkBCCImageAlgorithm_h

#include "vtkBCCDataModelModule.h" // For export macro
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h" // For GetBCCInput

#include <string> // For GetBCCInput

class vtkBCCImageData;
class vtkDataObject;

class VTKBCCDATAMODEL_EXPORT vtkBCCImageAlgorithm : public vtkImageAlgorithm
{
public:
  vtkTypeMacro(vtkBCCImageAlgorithm, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo) override;

protected:
  vtkBCCImageAlgorithm();
  ~vtkBCCImageAlgorithm() override;

  /**
   * Whether output `port` is a BCC volume (default: yes).
   */
  virtual bool OutputIsBCC(int port);

  /**
   * Creates the output data objects (vtkBCCImageData or vtkImageData).
   */
  virtual int RequestDataObject(
    vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo);

  /**
   * The BCC view of input `port`, connection `connection`; nullptr and an
   * error message when the input is missing or not a BCC volume.
   */
  vtkSmartPointer<vtkBCCImageData> GetBCCInput(
    vtkInformationVector** inInfo, int port = 0, int connection = 0);

private:
  vtkBCCImageAlgorithm(const vtkBCCImageAlgorithm&) = delete;
  void operator=(const vtkBCCImageAlgorithm&) = delete;
};

#ifndef __VTK_WRAP__
namespace bcc
{
/**
 * The BCC view of a filter's input (vtkBCCImageData::GetBCCView: a
 * vtkBCCImageData, or a vtkImageData carrying the field-data description),
 * or nullptr after an error on `algorithm` that says why and ends with
 * `forCartesian` (what to use for Cartesian data); `subject` names the input
 * in that error.
 */
VTKBCCDATAMODEL_EXPORT vtkSmartPointer<vtkBCCImageData> GetBCCInput(vtkAlgorithm* algorithm,
  vtkDataObject* input, const char* forCartesian, const std::string& subject = "The input");
}
#endif

#endif
