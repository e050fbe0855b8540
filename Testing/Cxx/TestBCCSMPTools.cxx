// Tests vtkBCCSMPTools, the thread setting of the suite's parallel loops: on
// VTK's Sequential default the loops still run on several threads (STDThread
// inside a local scope, the global backend unchanged), SetNumberOfThreads(1)
// keeps them on the calling thread, n caps the threads, nested loops run on
// their caller's thread, and a filter's output does not depend on the count.
#include "BCCTestUtilities.h"

#include "vtkBCCAnalyticSource.h"
#include "vtkBCCGradientFilter.h"
#include "vtkBCCSMPTools.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <chrono>
#include <cstring>
#include <mutex>
#include <set>
#include <string>
#include <thread>

namespace
{
/** The distinct threads that ran a loop of `count` items that each take 2 ms. */
std::set<std::thread::id> ThreadsOfLoop(vtkIdType count)
{
  std::mutex lock;
  std::set<std::thread::id> threads;
  vtkBCCSMPTools::For(0, count, 1, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    std::lock_guard<std::mutex> guard(lock);
    threads.insert(std::this_thread::get_id());
  });
  return threads;
}

vtkSmartPointer<vtkDataArray> GradientWithThreads(int threads)
{
  vtkBCCSMPTools::SetNumberOfThreads(threads);
  vtkNew<vtkBCCAnalyticSource> source;
  source->SetLatticeToBCC();
  source->SetSizeModeToDimensions();
  source->SetDimensions(16, 16, 32);
  vtkNew<vtkBCCGradientFilter> gradient;
  gradient->SetInputConnection(source->GetOutputPort());
  gradient->SetMethodToCentralDifferences3();
  gradient->Update();
  return vtkImageData::SafeDownCast(gradient->GetOutputDataObject(0))
    ->GetPointData()
    ->GetArray("Gradient");
}
}

int main(int, char*[])
{
  const std::string globalBackend = vtkSMPTools::GetBackend();
  const bool sequentialDefault = globalBackend == "Sequential";
  const unsigned cores = std::thread::hardware_concurrency();

  vtkBCCSMPTools::SetNumberOfThreads(1);
  BCC_CHECK(std::strcmp(vtkBCCSMPTools::GetBackend(), "Sequential") == 0);
  BCC_CHECK(vtkBCCSMPTools::GetEstimatedNumberOfThreads() == 1);
  const std::set<std::thread::id> one = ThreadsOfLoop(64);
  BCC_CHECK(one.size() == 1 && *one.begin() == std::this_thread::get_id());

  vtkBCCSMPTools::SetNumberOfThreads(0);
  if (sequentialDefault)
  {
    BCC_CHECK(std::strcmp(vtkBCCSMPTools::GetBackend(), "STDThread") == 0);
  }
  if (cores >= 2)
  {
    BCC_CHECK(vtkBCCSMPTools::GetEstimatedNumberOfThreads() >= 2);
    const std::set<std::thread::id> all = ThreadsOfLoop(64);
    BCC_CHECK(all.size() >= 2);
    // The global backend is as it was: the suite's scope is local.
    BCC_CHECK(globalBackend == vtkSMPTools::GetBackend());

    vtkBCCSMPTools::SetNumberOfThreads(2);
    BCC_CHECK(vtkBCCSMPTools::GetEstimatedNumberOfThreads() == 2);
    BCC_CHECK(ThreadsOfLoop(64).size() <= 2);

    // A loop inside a loop runs on the thread of its caller.
    vtkBCCSMPTools::SetNumberOfThreads(0);
    std::mutex lock;
    bool nestedStayed = true;
    vtkBCCSMPTools::For(0, 8, 1, [&](vtkIdType, vtkIdType) {
      const std::thread::id outer = std::this_thread::get_id();
      const std::set<std::thread::id> inner = ThreadsOfLoop(4);
      std::lock_guard<std::mutex> guard(lock);
      nestedStayed = nestedStayed && inner.size() == 1 && *inner.begin() == outer;
    });
    BCC_CHECK(nestedStayed);
  }
  else
  {
    std::printf("one core: the multi-thread checks are skipped\n");
  }

  // Negative counts are refused and leave the setting alone.
  vtkBCCSMPTools::SetNumberOfThreads(3);
  vtkBCCSMPTools::SetNumberOfThreads(-2);
  BCC_CHECK(vtkBCCSMPTools::GetNumberOfThreads() == 3);

  // The same gradients on one thread and on all of them.
  vtkSmartPointer<vtkDataArray> serial = GradientWithThreads(1);
  vtkSmartPointer<vtkDataArray> parallel = GradientWithThreads(0);
  BCC_CHECK(serial && parallel && serial->GetNumberOfValues() == parallel->GetNumberOfValues());
  if (serial && parallel)
  {
    bool same = true;
    for (vtkIdType i = 0; i < serial->GetNumberOfValues() && same; ++i)
    {
      same = serial->GetComponent(i / 3, static_cast<int>(i % 3)) ==
        parallel->GetComponent(i / 3, static_cast<int>(i % 3));
    }
    BCC_CHECK(same);
  }
  return bcctest::Finish("TestBCCSMPTools");
}
