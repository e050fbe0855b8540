#include "vtkBCCSMPTools.h"

#include "vtkObjectFactory.h"

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <thread>

vtkStandardNewMacro(vtkBCCSMPTools);

namespace
{
/** VTKBCC_THREADS as a thread count, or 0 when unset or not a count >= 0. */
int ThreadsFromEnvironment()
{
  const char* text = std::getenv("VTKBCC_THREADS");
  if (!text || !*text)
  {
    return 0;
  }
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text, &end, 10);
  if (errno != 0 || *end != '\0' || value < 0 || value > 4096)
  {
    vtkGenericWarningMacro("VTKBCC_THREADS='" << text
                                              << "' is not a thread count from 0 to 4096; ignored.");
    return 0;
  }
  return static_cast<int>(value);
}

std::atomic<int>& Threads()
{
  static std::atomic<int> threads(ThreadsFromEnvironment());
  return threads;
}

bool GlobalBackendIsSequential()
{
  return std::strcmp(vtkSMPTools::GetBackend(), "Sequential") == 0;
}
}

//------------------------------------------------------------------------------
void vtkBCCSMPTools::SetNumberOfThreads(int threads)
{
  if (threads < 0)
  {
    vtkGenericWarningMacro("vtkBCCSMPTools: the thread count must be 0 (all) or positive, got "
      << threads << "; unchanged.");
    return;
  }
  Threads() = threads;
}

//------------------------------------------------------------------------------
int vtkBCCSMPTools::GetNumberOfThreads()
{
  return Threads();
}

//------------------------------------------------------------------------------
const char* vtkBCCSMPTools::GetBackend()
{
  if (GlobalBackendIsSequential() && Threads() != 1)
  {
    return "STDThread";
  }
  return vtkSMPTools::GetBackend();
}

//------------------------------------------------------------------------------
int vtkBCCSMPTools::GetEstimatedNumberOfThreads()
{
  const int threads = Threads();
  if (threads == 1)
  {
    return 1;
  }
  if (GlobalBackendIsSequential())
  {
    const int cores = static_cast<int>(std::thread::hardware_concurrency());
    const int available = cores > 0 ? cores : 1;
    return threads > 0 && threads < available ? threads : available;
  }
  const int estimated = vtkSMPTools::GetEstimatedNumberOfThreads();
  return threads > 0 && threads < estimated ? threads : estimated;
}

//------------------------------------------------------------------------------
const char* vtkBCCSMPTools::ScopeBackend()
{
  if (vtkSMPTools::IsParallelScope())
  {
    return nullptr; // nested: vtkSMPTools runs it on this thread
  }
  const int threads = Threads();
  if (threads == 1)
  {
    return "Sequential";
  }
  if (GlobalBackendIsSequential())
  {
    return "STDThread";
  }
  return threads > 0 ? vtkSMPTools::GetBackend() : nullptr;
}

//------------------------------------------------------------------------------
void vtkBCCSMPTools::RunInScope(const char* backend, void (*body)(void*), void* data)
{
  vtkSMPTools::LocalScope(vtkSMPTools::Config(vtkBCCSMPTools::GetNumberOfThreads(), backend, false),
    [&]() { body(data); });
}

//------------------------------------------------------------------------------
void vtkBCCSMPTools::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfThreads: " << vtkBCCSMPTools::GetNumberOfThreads() << "\n";
  os << indent << "Backend: " << vtkBCCSMPTools::GetBackend() << "\n";
  os << indent << "EstimatedNumberOfThreads: " << vtkBCCSMPTools::GetEstimatedNumberOfThreads()
     << "\n";
}
