// Tests the memory budget of vtkBCCAllocation.h: where it comes from
// (bcc::SetMemoryBudget over VTKBCC_MEMORY_BUDGET over MemAvailable, a value
// that is not a number of bytes ignored), the refusal's wording (the bytes
// needed, per sample, the bytes available and their source, what to do
// instead), and an algorithm refusing up front with an error and an empty
// output, then working again under the default budget.
#include "BCCTestUtilities.h"

#include "vtkBCCAllocation.h"
#include "vtkBCCAnalyticSource.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"

#include <cstdlib>
#include <string>

namespace
{
bool Contains(const std::string& text, const std::string& part)
{
  const bool found = text.find(part) != std::string::npos;
  if (!found)
  {
    std::printf("'%s' does not contain '%s'\n", text.c_str(), part.c_str());
  }
  return found;
}

void CountError(vtkObject*, unsigned long, void* clientData, void*)
{
  ++*static_cast<int*>(clientData);
}
}

int main(int, char*[])
{
  unsetenv("VTKBCC_MEMORY_BUDGET");
  std::string source;
  const double available = bcc::MemoryBudget(&source);
  BCC_CHECK(available > 0.0);
  BCC_CHECK(Contains(source, "MemAvailable"));

  setenv("VTKBCC_MEMORY_BUDGET", "4096", 1);
  BCC_CHECK(bcc::MemoryBudget(&source) == 4096.0);
  BCC_CHECK(source == "VTKBCC_MEMORY_BUDGET");
  setenv("VTKBCC_MEMORY_BUDGET", "12G", 1); // not a number of bytes: ignored
  BCC_CHECK(bcc::MemoryBudget(&source) > 4096.0);
  BCC_CHECK(Contains(source, "not understood"));

  bcc::SetMemoryBudget(1000.0); // the program's limit wins over the variable
  setenv("VTKBCC_MEMORY_BUDGET", "4096", 1);
  BCC_CHECK(bcc::MemoryBudget(&source) == 1000.0);
  BCC_CHECK(source == "bcc::SetMemoryBudget");
  BCC_CHECK(bcc::MemoryBudgetRefusal(1000.0, "X", "do Y", 10.0).empty());
  const std::string refusal = bcc::MemoryBudgetRefusal(2000.5, "The thing", "do Y", 100.0);
  BCC_CHECK(Contains(refusal, "Memory budget: The thing needs 1.95 KiB (2001 bytes: "));
  BCC_CHECK(Contains(refusal, "20 B/sample x 100 samples"));
  BCC_CHECK(Contains(refusal, "more than the 1000 bytes available (bcc::SetMemoryBudget); do Y."));
  BCC_CHECK(bcc::FormatBytes(1.5 * 1024 * 1024 * 1024) == "1.5 GiB");

  // 16 x 16 x 32 double samples: 64 KiB, over the budget.
  vtkNew<vtkBCCAnalyticSource> analytic;
  analytic->SetSizeModeToDimensions();
  analytic->SetDimensions(16, 16, 32);
  int errors = 0;
  vtkNew<vtkCallbackCommand> count;
  count->SetCallback(CountError);
  count->SetClientData(&errors);
  analytic->AddObserver(vtkCommand::ErrorEvent, count);
  analytic->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, count);
  analytic->Update();
  BCC_CHECK(errors > 0);
  BCC_CHECK(analytic->GetOutput()->GetNumberOfPoints() == 0);

  bcc::SetMemoryBudget(0.0); // back to the default
  unsetenv("VTKBCC_MEMORY_BUDGET");
  BCC_CHECK(Contains((bcc::MemoryBudget(&source), source), "MemAvailable"));
  errors = 0;
  analytic->Modified();
  analytic->Update();
  BCC_CHECK(errors == 0);
  BCC_CHECK(analytic->GetOutput()->GetNumberOfPoints() == 16 * 16 * 32);
  return bcctest::Finish("TestBCCMemoryBudget");
}
