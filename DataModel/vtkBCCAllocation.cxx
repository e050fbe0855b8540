#include "vtkBCCAllocation.h"

#include "vtkObject.h"

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace
{
// The budget of bcc::SetMemoryBudget; 0: the default.
std::atomic<double> ProgramBudget{ 0.0 };

// Bytes of a VTKBCC_MEMORY_BUDGET value (a positive decimal integer, as the
// readers' file rules take it: bcc::files::MemoryBudget); NaN otherwise.
double ParseBytes(const char* text)
{
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text, &end, 10);
  return errno == 0 && end != text && *end == '\0' && value > 0 ? static_cast<double>(value)
                                                                 : std::nan("");
}

// MemAvailable of /proc/meminfo in bytes; NaN when it cannot be read. Read
// unbuffered into a stack buffer (the file is a few KiB): a check allocates
// nothing and runs little code (it precedes every large allocation).
double MemAvailable()
{
  std::FILE* file = std::fopen("/proc/meminfo", "r");
  if (!file)
  {
    return std::nan("");
  }
  std::setvbuf(file, nullptr, _IONBF, 0);
  char text[8192];
  const size_t length = std::fread(text, 1, sizeof(text) - 1, file);
  std::fclose(file);
  text[length] = '\0';
  const char* key = "\nMemAvailable:";
  const char* found = std::strncmp(text, key + 1, std::strlen(key + 1)) == 0
    ? text
    : std::strstr(text, key);
  if (!found)
  {
    return std::nan("");
  }
  found = std::strchr(found + 1, ':') + 1;
  char* end = nullptr;
  const double kilobytes = std::strtod(found, &end);
  return end != found && kilobytes >= 0.0 ? kilobytes * 1024.0 : std::nan("");
}
}

namespace bcc
{
//------------------------------------------------------------------------------
double MemoryBudget(std::string* source)
{
  const double program = ProgramBudget.load();
  if (program > 0.0)
  {
    if (source)
    {
      *source = "bcc::SetMemoryBudget";
    }
    return program;
  }
  std::string ignored;
  if (const char* text = std::getenv("VTKBCC_MEMORY_BUDGET"))
  {
    const double bytes = ParseBytes(text);
    if (std::isfinite(bytes))
    {
      if (source)
      {
        *source = "VTKBCC_MEMORY_BUDGET";
      }
      return bytes;
    }
    ignored = std::string("; VTKBCC_MEMORY_BUDGET='") + text + "' not understood, ignored";
  }
  const double available = MemAvailable();
  if (std::isfinite(available))
  {
    if (source)
    {
      *source = "MemAvailable in /proc/meminfo" + ignored;
    }
    return available;
  }
  if (source)
  {
    *source = "no budget: /proc/meminfo unreadable" + ignored;
  }
  return std::numeric_limits<double>::infinity();
}

//------------------------------------------------------------------------------
void SetMemoryBudget(double bytes)
{
  ProgramBudget.store(bytes > 0.0 && std::isfinite(bytes) ? bytes : 0.0);
}

//------------------------------------------------------------------------------
std::string FormatBytes(double bytes)
{
  char text[64];
  const double KiB = 1024.0, MiB = KiB * KiB, GiB = MiB * KiB, TiB = GiB * KiB;
  if (!std::isfinite(bytes))
  {
    return "unlimited";
  }
  if (bytes >= TiB)
  {
    std::snprintf(text, sizeof(text), "%.3g TiB", bytes / TiB);
  }
  else if (bytes >= GiB)
  {
    std::snprintf(text, sizeof(text), "%.3g GiB", bytes / GiB);
  }
  else if (bytes >= MiB)
  {
    std::snprintf(text, sizeof(text), "%.3g MiB", bytes / MiB);
  }
  else if (bytes >= KiB)
  {
    std::snprintf(text, sizeof(text), "%.3g KiB", bytes / KiB);
  }
  else
  {
    std::snprintf(text, sizeof(text), "%.0f bytes", bytes);
  }
  return text;
}

//------------------------------------------------------------------------------
std::string MemoryBudgetRefusal(
  double bytesNeeded, const std::string& what, const std::string& instead, double samples)
{
  std::string source;
  const double budget = MemoryBudget(&source);
  if (!(bytesNeeded > budget))
  {
    return std::string();
  }
  std::ostringstream message;
  char exact[64];
  std::snprintf(exact, sizeof(exact), "%.0f bytes", std::ceil(bytesNeeded));
  message << "Memory budget: " << what << " needs " << FormatBytes(bytesNeeded) << " (" << exact;
  if (samples > 0.0)
  {
    char perSample[96];
    std::snprintf(perSample, sizeof(perSample), ": %.3g B/sample x %.4g samples",
      bytesNeeded / samples, samples);
    message << perSample;
  }
  message << "), more than the " << FormatBytes(budget) << " available (" << source << "); "
          << instead << ". Nothing was allocated.";
  return message.str();
}

//------------------------------------------------------------------------------
bool CheckMemoryBudget(vtkObject* object, double bytesNeeded, const std::string& what,
  const std::string& instead, double samples)
{
  const std::string refusal = MemoryBudgetRefusal(bytesNeeded, what, instead, samples);
  if (refusal.empty())
  {
    return true;
  }
  vtkErrorWithObjectMacro(object, << refusal);
  return false;
}
}
