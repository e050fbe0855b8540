/**
 * @class   vtkBCCSMPTools
 * @brief   the thread setting of the suite's parallel loops
 *
 * Every parallel loop of the suite (interpolator set-up and evaluation,
 * prefilters, gradients, resampling, the BCC to tetrahedra conversion, the CPU
 * ray caster) runs through vtkBCCSMPTools::For instead of vtkSMPTools::For.
 * It differs in one way: when VTK's global SMP backend is "Sequential" (the
 * default of Debian's VTK, and of any VTK built without a chosen
 * VTK_SMP_IMPLEMENTATION_TYPE), the suite's loops still run on several
 * threads, on the "STDThread" backend inside a vtkSMPTools::LocalScope; the
 * global setting is left as the user set it, and another global backend
 * (STDThread, TBB, OpenMP) is used as it is.
 *
 * SetNumberOfThreads(n) caps the threads: 0 (the default) lets the backend
 * choose (all cores for STDThread), 1 runs the loops on the calling thread,
 * n > 1 uses at most n threads. The environment variable VTKBCC_THREADS gives
 * the initial value (set it before starting ParaView); the command line's
 * `--threads N` sets it too. Results never depend on the thread count: every
 * loop writes disjoint outputs. A loop started inside another parallel loop
 * runs on the thread that started it, as vtkSMPTools does.
 *
 * @sa vtkSMPTools
 */
#ifndef vtkBCCSMPTools_h
#define vtkBCCSMPTools_h

#include "vtkBCCDataModelModule.h" // For export macro
#include "vtkObject.h"

#ifndef __VTK_WRAP__
#include "vtkSMPTools.h" // For For

#include <type_traits> // For std::remove_reference
#include <utility>     // For std::forward
#endif

class VTKBCCDATAMODEL_EXPORT vtkBCCSMPTools : public vtkObject
{
public:
  static vtkBCCSMPTools* New();
  vtkTypeMacro(vtkBCCSMPTools, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The most threads a loop of the suite uses: 0 = as many as the backend
   * offers (the default, or VTKBCC_THREADS when set), 1 = the calling thread
   * only, n > 1 = at most n. Negative values are an error (ignored).
   */
  static void SetNumberOfThreads(int threads);
  static int GetNumberOfThreads();
  ///@}

  /**
   * The backend the suite's loops run on now: "STDThread" when VTK's global
   * backend is "Sequential" and more than one thread is allowed, otherwise
   * the global backend.
   */
  static const char* GetBackend();

  /**
   * How many threads a loop started now may use (1 when the loops run on the
   * calling thread).
   */
  static int GetEstimatedNumberOfThreads();

#ifndef __VTK_WRAP__
  ///@{
  /**
   * vtkSMPTools::For on the suite's backend and thread count: functor(begin,
   * end) on sub-ranges of [first, last), optionally of at least grain items.
   */
  template <typename Functor>
  static void For(vtkIdType first, vtkIdType last, vtkIdType grain, Functor&& functor)
  {
    const char* backend = vtkBCCSMPTools::ScopeBackend();
    if (!backend)
    {
      vtkSMPTools::For(first, last, grain, functor);
      return;
    }
    struct Loop
    {
      vtkIdType First, Last, Grain;
      typename std::remove_reference<Functor>::type* Body;
    } loop{ first, last, grain, &functor };
    vtkBCCSMPTools::RunInScope(backend, [](void* data) {
      auto* l = static_cast<Loop*>(data);
      vtkSMPTools::For(l->First, l->Last, l->Grain, *l->Body);
    }, &loop);
  }
  template <typename Functor>
  static void For(vtkIdType first, vtkIdType last, Functor&& functor)
  {
    vtkBCCSMPTools::For(first, last, 0, std::forward<Functor>(functor));
  }
  ///@}
#endif

protected:
  vtkBCCSMPTools() = default;
  ~vtkBCCSMPTools() override = default;

private:
  vtkBCCSMPTools(const vtkBCCSMPTools&) = delete;
  void operator=(const vtkBCCSMPTools&) = delete;

  /**
   * The backend of a LocalScope around the next loop, or nullptr to call
   * vtkSMPTools as it is (nested loop, or nothing to change).
   */
  static const char* ScopeBackend();

#ifndef __VTK_WRAP__
  /**
   * Calls body(data) inside a vtkSMPTools::LocalScope of `backend` and the
   * suite's thread count. Out of line, so that the scope's configuration
   * code exists once, not in every loop's instantiation.
   */
  static void RunInScope(const char* backend, void (*body)(void*), void* data);
#endif
};

#endif
