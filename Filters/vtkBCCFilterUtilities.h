/**
 * @file vtkBCCFilterUtilities.h
 * @brief Private helpers of BCC::Filters: a vtkSMPTools loop with progress,
 *        and storing computed (double) samples into an array of any type.
 *
 * A private header of the module (not installed). It uses VTK, hence the
 * vtkBCC prefix: the bcc prefix is kept for the VTK-free headers of Core/.
 */
#ifndef vtkBCCFilterUtilities_h
#define vtkBCCFilterUtilities_h

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkType.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <type_traits>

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

/**
 * vtkAlgorithm::UpdateProgress fires observers and must be called from the
 * thread that runs the pipeline, so the range is processed in a few
 * consecutive blocks, each one a vtkSMPTools::For, with progress reported and
 * AbortExecute checked between blocks.
 *
 * Calls functor(begin, end) on sub-ranges of [first, last) in parallel.
 * Progress goes from progressStart to progressEnd over the call. Returns
 * false when the algorithm was aborted (the remaining blocks are skipped).
 */
template <typename Functor>
bool ParallelForWithProgress(vtkAlgorithm* algorithm, vtkIdType first, vtkIdType last,
  Functor&& functor, double progressStart = 0.0, double progressEnd = 1.0, int blocks = 10)
{
  const vtkIdType count = last - first;
  if (count <= 0)
  {
    algorithm->UpdateProgress(progressEnd);
    return !algorithm->GetAbortExecute();
  }
  const vtkIdType blockSize = std::max<vtkIdType>(1, (count + blocks - 1) / blocks);
  algorithm->UpdateProgress(progressStart);
  for (vtkIdType begin = first; begin < last; begin += blockSize)
  {
    if (algorithm->GetAbortExecute())
    {
      return false;
    }
    const vtkIdType end = std::min(last, begin + blockSize);
    vtkSMPTools::For(begin, end, functor);
    const double done = static_cast<double>(end - first) / static_cast<double>(count);
    algorithm->UpdateProgress(progressStart + (progressEnd - progressStart) * done);
  }
  return true;
}

/**
 * A double converted to T: unchanged (up to precision) for floating-point T;
 * rounded to nearest and clamped to T's range for integer T, where NaN
 * becomes 0 (an integer cannot hold it).
 */
template <typename T>
T ConvertSample(double v)
{
  if (std::is_floating_point<T>::value)
  {
    return static_cast<T>(v);
  }
  if (std::isnan(v))
  {
    return T(0);
  }
  const double lo = static_cast<double>(std::numeric_limits<T>::lowest());
  const double hi = static_cast<double>(std::numeric_limits<T>::max());
  if (v <= lo)
  {
    return std::numeric_limits<T>::lowest();
  }
  if (v >= hi)
  {
    return std::numeric_limits<T>::max();
  }
  return static_cast<T>(std::round(v));
}

/**
 * Writes doubles into a contiguous (AoS) array of any scalar type,
 * converting with ConvertSample. Safe to use from several threads on
 * disjoint ranges.
 */
class ConvertingWriter
{
public:
  explicit ConvertingWriter(vtkDataArray* array)
    : Base(array->GetVoidPointer(0))
    , Type(array->GetDataType())
  {
  }
  /** Stores values[0, n) at value indices [start, start + n). */
  void Write(vtkIdType start, const double* values, vtkIdType n) const
  {
    switch (this->Type)
    {
      vtkTemplateMacro(WriteTyped(static_cast<VTK_TT*>(this->Base) + start, values, n));
    }
  }

private:
  template <typename T>
  static void WriteTyped(T* out, const double* values, vtkIdType n)
  {
    for (vtkIdType m = 0; m < n; ++m)
    {
      out[m] = ConvertSample<T>(values[m]);
    }
  }
  void* Base;
  int Type;
};

/**
 * Asks an input for exactly the storage extent `extent` as one piece: sets
 * UPDATE_EXTENT and piece 0 of 1 without ghost levels. A filter that chose
 * the input extent itself (the whole volume, or its output piece grown by a
 * stencil) must do this, or an upstream source that produces sub-extents
 * would split the extent again by the piece request copied from downstream.
 */
inline void RequestInputExtent(vtkInformation* inInfo, const int extent[6])
{
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
}
}

#endif
