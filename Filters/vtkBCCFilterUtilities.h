/**
 * @file vtkBCCFilterUtilities.h
 * @brief Private helpers of BCC::Filters: a vtkBCCSMPTools loop with progress,
 *        forwarding a helper object's progress into a filter's, a filter's BCC
 *        input (or the error that it has none), and storing
 *        computed (double) samples into an array of any type (plus the
 *        allocation guards of vtkBCCAllocation.h, included here).
 *
 * A private header of the module (not installed). It uses VTK, hence the
 * vtkBCC prefix: the bcc prefix is kept for the VTK-free headers of Core/.
 */
#ifndef vtkBCCFilterUtilities_h
#define vtkBCCFilterUtilities_h

#include "bccSampleGrid.h" // OutOfDomain, SampleGrid
#include "vtkAlgorithm.h"
#include "vtkBCCAllocation.h" // ReportingOutOfMemory, AllocateTuples
#include "vtkBCCImageAlgorithm.h" // GetBCCInput
#include "vtkBCCImageData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkBCCSMPTools.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkType.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

namespace bcc
{
/**
 * The out-of-domain policy of a globally prefiltered scheme beyond its sample
 * bounds: clamps `x` into `bounds` (xmin, xmax, ...), marking the clamped axes
 * in `clamped`. For a point outside under the NaN or Constant policy it writes
 * the value (NaN or the constant) and, when `gradient` is given, the gradient
 * (NaN or zero), and returns true: the point is done. Otherwise (inside, or
 * the Clamp policy) it returns false and the clamped `x` is to be evaluated.
 */
inline bool ApplyOutOfDomainPolicy(
  double x[3], const double bounds[6], const SampleGrid& grid, bool clamped[3], double& value,
  double* gradient)
{
  bool outside = false;
  for (int a = 0; a < 3; ++a)
  {
    const double lo = bounds[2 * a], hi = bounds[2 * a + 1];
    if (x[a] < lo || x[a] > hi)
    {
      outside = clamped[a] = true;
      x[a] = x[a] < lo ? lo : hi;
    }
  }
  if (!outside || grid.Policy == OutOfDomain::Clamp)
  {
    return false;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool constant = grid.Policy == OutOfDomain::Constant;
  value = constant ? grid.Constant : nan;
  if (gradient)
  {
    std::fill(gradient, gradient + 3, constant ? 0.0 : nan);
  }
  return true;
}

/**
 * vtkAlgorithm::UpdateProgress fires observers and must be called from the
 * thread that runs the pipeline, so the range is processed in a few
 * consecutive blocks, each one a vtkBCCSMPTools::For, with progress reported and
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
    vtkBCCSMPTools::For(begin, end, functor);
    const double done = static_cast<double>(end - first) / static_cast<double>(count);
    algorithm->UpdateProgress(progressStart + (progressEnd - progressStart) * done);
  }
  return true;
}

/**
 * While alive, forwards the ProgressEvents of `source` (call data: a double
 * in [0, 1], e.g. vtkBCCInterpolator::Initialize()) into `algorithm`'s
 * progress, mapped to [from, to], so that a pipeline's progress (ParaView's
 * progress bar) follows a long set-up inside RequestData.
 */
class ProgressForwarder
{
public:
  ProgressForwarder(vtkAlgorithm* algorithm, vtkObject* source, double from, double to)
    : Algorithm(algorithm)
    , Source(source)
    , From(from)
    , To(to)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback(&ProgressForwarder::Forward);
    this->Tag = source->AddObserver(vtkCommand::ProgressEvent, this->Command);
  }
  ~ProgressForwarder() { this->Source->RemoveObserver(this->Tag); }
  ProgressForwarder(const ProgressForwarder&) = delete;
  ProgressForwarder& operator=(const ProgressForwarder&) = delete;

private:
  static void Forward(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<ProgressForwarder*>(clientData);
    if (callData)
    {
      const double progress = *static_cast<const double*>(callData);
      self->Algorithm->UpdateProgress(self->From + (self->To - self->From) * progress);
    }
  }
  vtkAlgorithm* Algorithm;
  vtkObject* Source;
  double From, To;
  vtkNew<vtkCallbackCommand> Command;
  unsigned long Tag = 0;
};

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
