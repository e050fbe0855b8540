/**
 * @file vtkBCCAllocation.h
 * @brief Allocation failures as errors and the memory budget: the suite's
 *        algorithms (BCC::Filters, BCC::IO, BCC::Rendering) size their outputs
 *        through these helpers so that a volume too large for the machine ends
 *        in a clear vtkErrorMacro-style error and an empty output instead of
 *        swapping, std::terminate or abort().
 *
 * The memory budget is the number of bytes an algorithm may allocate, the
 * first of: bcc::SetMemoryBudget(bytes) (a program's own limit); the
 * environment variable VTKBCC_MEMORY_BUDGET (a positive number of bytes, e.g.
 * 12884901888 for 12 GiB; the same variable sets the readers' limit on a
 * file's decoded size, bcc::files::MemoryBudget, 4 GiB when unset);
 * MemAvailable of /proc/meminfo, read at every check (what the kernel can
 * hand out without swapping). Without any of them there is no budget.
 *
 * Before it allocates, an algorithm estimates the peak bytes of what the user
 * selected (its output and work space, from the measured bytes per sample of
 * `python3 -m vtkbcc memory` with a margin, or the exact sizes of its arrays)
 * and calls bcc::CheckMemoryBudget, which refuses up front with an error
 * naming the bytes needed, the bytes available and what to do instead.
 * bcc::AllocateTuples checks every array it sizes against the budget too.
 *
 * A header of BCC::DataModel, below the modules that use it (BCC::Filters,
 * BCC::IO, BCC::Rendering), installed for that reason; it is not part of the suite's
 * user-facing API. It uses VTK, hence the vtkBCC prefix.
 */
#ifndef vtkBCCAllocation_h
#define vtkBCCAllocation_h

#include "vtkAlgorithm.h"
#include "vtkBCCDataModelModule.h" // For export macro
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkType.h"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <new>
#include <string>

namespace bcc
{
/**
 * The memory budget in bytes (see the file comment); infinity when there is
 * none. `source`, when not null, receives where it comes from (e.g.
 * "MemAvailable in /proc/meminfo").
 */
VTKBCCDATAMODEL_EXPORT double MemoryBudget(std::string* source = nullptr);

/**
 * Sets the budget of this process to `bytes` (it then takes precedence over
 * VTKBCC_MEMORY_BUDGET and MemAvailable); 0 or a negative value returns to the
 * default.
 */
VTKBCCDATAMODEL_EXPORT void SetMemoryBudget(double bytes);

/** `bytes` for people: "4.60 GiB", "12.0 MiB", "512 bytes". */
VTKBCCDATAMODEL_EXPORT std::string FormatBytes(double bytes);

/**
 * The refusal CheckMemoryBudget reports (see there) when `bytesNeeded` does
 * not fit the budget, else an empty string: for callers that report errors
 * their own way (the mappers).
 */
VTKBCCDATAMODEL_EXPORT std::string MemoryBudgetRefusal(double bytesNeeded,
  const std::string& what, const std::string& instead = "use a smaller volume",
  double samples = 0.0);

/**
 * True when `bytesNeeded` fits the budget; otherwise an error on `object`
 * (vtkErrorWithObjectMacro) that names what needs the memory, the bytes it
 * needs (with the bytes per sample and the sample count when `samples` > 0:
 * bytesNeeded / samples B/sample x samples), the bytes available and what
 * to do `instead`, and false. Call it before allocating.
 */
VTKBCCDATAMODEL_EXPORT bool CheckMemoryBudget(vtkObject* object, double bytesNeeded,
  const std::string& what, const std::string& instead = "use a smaller volume",
  double samples = 0.0);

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
 * and returns false when the memory cannot be had: more than the memory
 * budget (CheckMemoryBudget) or not given by malloc. The memory is probed with
 * malloc first: Debian's VTK (built without NDEBUG) calls abort() when an
 * array allocation fails, so asking the array directly is not safe.
 */
inline bool AllocateTuples(vtkAlgorithm* algorithm, vtkDataArray* array, vtkIdType tuples)
{
  const vtkIdType components = std::max(1, array->GetNumberOfComponents());
  const double bytes = static_cast<double>(tuples) * static_cast<double>(components) *
    static_cast<double>(array->GetDataTypeSize());
  const char* name = array->GetName() ? array->GetName() : "";
  if (tuples >= 0 &&
    !CheckMemoryBudget(algorithm, bytes,
      std::string("The array '") + name + "' of " + std::to_string(tuples) + " tuples",
      "use a smaller volume or extent"))
  {
    return false;
  }
  void* probe = (tuples < 0 || bytes > static_cast<double>(std::numeric_limits<std::size_t>::max()))
    ? nullptr
    : std::malloc(static_cast<std::size_t>(bytes) + 1);
  if (!probe)
  {
    vtkErrorWithObjectMacro(algorithm,
      "Out of memory: cannot allocate " << tuples << " tuples of " << components << " x "
                                        << array->GetDataTypeSize() << " bytes ("
                                        << bytes / (1024.0 * 1024.0 * 1024.0)
                                        << " GiB) for array '" << name << "'.");
    return false;
  }
  std::free(probe);
  array->SetNumberOfTuples(tuples);
  return true;
}

}

#endif
