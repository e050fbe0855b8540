/**
 * @file vtkBCCAllocation.h
 * @brief Allocation failures as errors: the suite's algorithms (BCC::Filters,
 *        BCC::IO) size their outputs through these helpers so that a volume
 *        too large for the machine ends in a clear vtkErrorMacro-style error
 *        and an empty output instead of std::terminate or abort().
 *
 * A header of BCC::DataModel, below the two modules that use it (BCC::Filters,
 * BCC::IO), installed for that reason; it is not part of the suite's
 * user-facing API. It uses VTK, hence the vtkBCC prefix.
 */
#ifndef vtkBCCAllocation_h
#define vtkBCCAllocation_h

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkType.h"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <new>

namespace bcc
{
/**
 * Runs request() (a ProcessRequest of the algorithm) and turns a failed
 * allocation into a clear error and a failed request with empty outputs.
 * VTK's arrays throw std::bad_alloc when they cannot allocate (e.g. a volume
 * of 10^11 samples); uncaught, it would abort the process.
 */
template <typename Request>
int ReportingOutOfMemory(vtkAlgorithm* algorithm, vtkInformationVector* outInfo, Request&& request)
{
  try
  {
    return request();
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorWithObjectMacro(algorithm,
      "Out of memory: " << algorithm->GetClassName()
                        << " could not allocate its output or work space (too many samples for "
                           "this machine?). The output is empty.");
    for (int port = 0; outInfo && port < outInfo->GetNumberOfInformationObjects(); ++port)
    {
      if (vtkDataObject* output = outInfo->GetInformationObject(port)->Get(vtkDataObject::DATA_OBJECT()))
      {
        output->Initialize();
      }
    }
    return 0;
  }
}

/**
 * Sizes `array` to `tuples` tuples, or reports a clear error on `algorithm`
 * and returns false when the memory cannot be had. The memory is probed with
 * malloc first: Debian's VTK (built without NDEBUG) calls abort() when an
 * array allocation fails, so asking the array directly is not safe.
 */
inline bool AllocateTuples(vtkAlgorithm* algorithm, vtkDataArray* array, vtkIdType tuples)
{
  const vtkIdType components = std::max(1, array->GetNumberOfComponents());
  const double bytes = static_cast<double>(tuples) * static_cast<double>(components) *
    static_cast<double>(array->GetDataTypeSize());
  void* probe = (tuples < 0 || bytes > static_cast<double>(std::numeric_limits<std::size_t>::max()))
    ? nullptr
    : std::malloc(static_cast<std::size_t>(bytes) + 1);
  if (!probe)
  {
    vtkErrorWithObjectMacro(algorithm,
      "Out of memory: cannot allocate " << tuples << " tuples of " << components << " x "
                                        << array->GetDataTypeSize() << " bytes ("
                                        << bytes / (1024.0 * 1024.0 * 1024.0)
                                        << " GiB) for array '"
                                        << (array->GetName() ? array->GetName() : "") << "'.");
    return false;
  }
  std::free(probe);
  array->SetNumberOfTuples(tuples);
  return true;
}

}

#endif
