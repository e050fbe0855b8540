#include "vtkBCCInterpolatorFactory.h"

#include "vtkBCCCartesianInterpolator.h"
#include "vtkBCCCosineBSplineInterpolator.h"
#include "vtkBCCImageInterpolator.h"
#include "vtkBCCQuinticBoxSplineInterpolator.h"
#include "vtkBCCTwoLatticeBSplineInterpolator.h"
#include "vtkObjectFactory.h"
#include "vtkSmartPointer.h"

#include <cstring>

vtkStandardNewMacro(vtkBCCInterpolatorFactory);

namespace
{
void SetMode(vtkBCCInterpolator*, int) {}
void SetMode(vtkBCCImageInterpolator* interpolator, int mode)
{
  interpolator->SetInterpolationMode(mode);
}
void SetMode(vtkBCCCartesianInterpolator* interpolator, int mode)
{
  interpolator->SetInterpolationMode(mode);
}

// The prefilter of the classes that take one (-1 for the others).
void SetPrefilter(vtkBCCInterpolator*, int) {}
void SetPrefilter(vtkBCCQuinticBoxSplineInterpolator* interpolator, int prefilter)
{
  interpolator->SetPrefilter(prefilter);
}
void SetPrefilter(vtkBCCCartesianInterpolator* interpolator, int prefilter)
{
  interpolator->SetPrefilter(prefilter);
}
int PrefilterOf(vtkBCCInterpolator*)
{
  return -1;
}
int PrefilterOf(vtkBCCQuinticBoxSplineInterpolator* interpolator)
{
  return interpolator->GetPrefilter();
}
int PrefilterOf(vtkBCCCartesianInterpolator* interpolator)
{
  return interpolator->GetPrefilter();
}

template <class T>
vtkBCCInterpolator* NewInMode(int mode, int prefilter)
{
  T* interpolator = T::New();
  SetMode(interpolator, mode);
  if (prefilter >= 0)
  {
    SetPrefilter(interpolator, prefilter);
  }
  return interpolator;
}

template <class T>
bool IsOfClass(vtkBCCInterpolator* interpolator)
{
  return T::SafeDownCast(interpolator) != nullptr;
}

/** The prefilter of an interpolator of class T (-1 when T takes none). */
template <class T>
int GetPrefilterOf(vtkBCCInterpolator* interpolator)
{
  return PrefilterOf(T::SafeDownCast(interpolator));
}

/**
 * One scheme: its name, its class (how to make one, how to recognise one),
 * its mode and its prefilter (-1: the class's default, and every prefilter
 * that has no row of its own).
 */
struct SchemeRow
{
  const char* Name;
  vtkBCCInterpolator* (*New)(int mode, int prefilter);
  bool (*IsOfClass)(vtkBCCInterpolator* interpolator);
  int (*PrefilterOf)(vtkBCCInterpolator* interpolator);
  int Mode;
  int Prefilter;
};

template <class T>
constexpr SchemeRow Row(const char* name, int mode = 0, int prefilter = -1)
{
  return { name, &NewInMode<T>, &IsOfClass<T>, &GetPrefilterOf<T>, mode, prefilter };
}

using Image = vtkBCCImageInterpolator;
using Cartesian = vtkBCCCartesianInterpolator;
using BoxSpline = vtkBCCQuinticBoxSplineInterpolator;

// The table, indexed by vtkBCCInterpolatorFactory::Scheme: the one place
// that names the schemes.
const SchemeRow Schemes[] = {
  Row<Image>("nearest", Image::NEAREST),
  Row<Image>("bilinear", Image::BILINEAR),
  Row<Image>("simplified-trilinear", Image::SIMPLIFIED_TRILINEAR),
  Row<Image>("bilinear-spatial", Image::BILINEAR_SPATIAL),
  Row<Image>("barycentric", Image::BARYCENTRIC),
  Row<Image>("trilinear-2", Image::TRILINEAR_2),
  Row<Image>("trilinear-6", Image::TRILINEAR_6),
  Row<Image>("sheared-trilinear", Image::SHEARED_TRILINEAR),
  Row<Image>("alternating-sheared-trilinear", Image::ALTERNATING_SHEARED_TRILINEAR),
  Row<vtkBCCCosineBSplineInterpolator>("cosine-bspline"),
  Row<vtkBCCQuinticBoxSplineInterpolator>("quintic-box-spline"),
  Row<Cartesian>("cc-trilinear", Cartesian::TRILINEAR),
  Row<Cartesian>("cc-cubic-bspline", Cartesian::CUBIC_BSPLINE),
  Row<Cartesian>("cc-catmull-rom", Cartesian::CATMULL_ROM),
  Row<BoxSpline>("quintic-box-spline-projection", 0, BoxSpline::ORTHOGONAL_PROJECTION),
  Row<BoxSpline>("quintic-box-spline-projection-fir", 0, BoxSpline::ORTHOGONAL_PROJECTION_FIR),
  Row<Cartesian>(
    "cc-cubic-bspline-projection", Cartesian::CUBIC_BSPLINE, Cartesian::ORTHOGONAL_PROJECTION),
  Row<vtkBCCTwoLatticeBSplineInterpolator>("two-lattice-cubic-bspline"),
};
static_assert(sizeof(Schemes) / sizeof(Schemes[0]) == vtkBCCInterpolatorFactory::NUMBER_OF_SCHEMES,
  "one row per vtkBCCInterpolatorFactory::Scheme");

/** Former names, still accepted by name lookups (state files, scripts). */
struct AliasRow
{
  const char* Name;
  int Scheme;
};
const AliasRow Aliases[] = {
  { "alternative-sheared-trilinear", vtkBCCInterpolatorFactory::ALTERNATING_SHEARED_TRILINEAR },
};
constexpr int NumberOfAliases = static_cast<int>(sizeof(Aliases) / sizeof(Aliases[0]));
}

//------------------------------------------------------------------------------
vtkBCCInterpolatorFactory::vtkBCCInterpolatorFactory() = default;

//------------------------------------------------------------------------------
vtkBCCInterpolatorFactory::~vtkBCCInterpolatorFactory() = default;

//------------------------------------------------------------------------------
vtkBCCInterpolator* vtkBCCInterpolatorFactory::New(int scheme)
{
  if (scheme < 0 || scheme >= NUMBER_OF_SCHEMES)
  {
    vtkErrorWithObjectMacro(nullptr, << "vtkBCCInterpolatorFactory: unknown scheme " << scheme
                           << "; valid schemes are 0 to " << NUMBER_OF_SCHEMES - 1 << ".");
    return nullptr;
  }
  return Schemes[scheme].New(Schemes[scheme].Mode, Schemes[scheme].Prefilter);
}

//------------------------------------------------------------------------------
vtkBCCInterpolator* vtkBCCInterpolatorFactory::NewByName(const char* name)
{
  const int scheme = GetSchemeFromName(name);
  if (scheme < 0)
  {
    vtkErrorWithObjectMacro(nullptr, << "vtkBCCInterpolatorFactory: unknown scheme name '"
                           << (name ? name : "(null)") << "'.");
    return nullptr;
  }
  return New(scheme);
}

//------------------------------------------------------------------------------
vtkBCCInterpolator* vtkBCCInterpolatorFactory::NewLike(vtkBCCInterpolator* interpolator)
{
  const int scheme = GetScheme(interpolator);
  if (scheme < 0)
  {
    vtkErrorWithObjectMacro(nullptr, << "vtkBCCInterpolatorFactory: "
                           << (interpolator ? interpolator->GetClassName() : "nullptr")
                           << " is not a scheme of the factory.");
    return nullptr;
  }
  return New(scheme);
}

//------------------------------------------------------------------------------
const char* vtkBCCInterpolatorFactory::GetSchemeName(int scheme)
{
  return (scheme >= 0 && scheme < NUMBER_OF_SCHEMES) ? Schemes[scheme].Name : nullptr;
}

//------------------------------------------------------------------------------
int vtkBCCInterpolatorFactory::GetSchemeFromName(const char* name)
{
  if (!name)
  {
    return -1;
  }
  for (int scheme = 0; scheme < NUMBER_OF_SCHEMES; ++scheme)
  {
    if (std::strcmp(name, Schemes[scheme].Name) == 0)
    {
      return scheme;
    }
  }
  for (const AliasRow& alias : Aliases)
  {
    if (std::strcmp(name, alias.Name) == 0)
    {
      return alias.Scheme;
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
int vtkBCCInterpolatorFactory::GetScheme(vtkBCCInterpolator* interpolator)
{
  // A row naming the interpolator's prefilter first, then its class's row.
  int fallback = -1;
  for (int scheme = 0; interpolator && scheme < NUMBER_OF_SCHEMES; ++scheme)
  {
    const SchemeRow& row = Schemes[scheme];
    if (!row.IsOfClass(interpolator) || row.Mode != interpolator->GetInterpolationMode())
    {
      continue;
    }
    if (row.Prefilter < 0)
    {
      fallback = fallback < 0 ? scheme : fallback;
    }
    else if (row.Prefilter == row.PrefilterOf(interpolator))
    {
      return scheme;
    }
  }
  return fallback;
}

//------------------------------------------------------------------------------
int vtkBCCInterpolatorFactory::GetNumberOfAliases()
{
  return NumberOfAliases;
}

//------------------------------------------------------------------------------
const char* vtkBCCInterpolatorFactory::GetAlias(int alias)
{
  return (alias >= 0 && alias < NumberOfAliases) ? Aliases[alias].Name : nullptr;
}

//------------------------------------------------------------------------------
int vtkBCCInterpolatorFactory::GetAliasScheme(int alias)
{
  return (alias >= 0 && alias < NumberOfAliases) ? Aliases[alias].Scheme : -1;
}

//------------------------------------------------------------------------------
bool vtkBCCInterpolatorFactory::IsBCCScheme(int scheme)
{
  if (scheme < 0 || scheme >= NUMBER_OF_SCHEMES)
  {
    return false;
  }
  const auto interpolator = vtkSmartPointer<vtkBCCInterpolator>::Take(
    Schemes[scheme].New(Schemes[scheme].Mode, Schemes[scheme].Prefilter));
  return interpolator->GetRequiresBCC();
}

//------------------------------------------------------------------------------
void vtkBCCInterpolatorFactory::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Schemes:";
  for (int scheme = 0; scheme < NUMBER_OF_SCHEMES; ++scheme)
  {
    os << " " << Schemes[scheme].Name;
  }
  os << "\n" << indent << "Aliases:";
  for (const AliasRow& alias : Aliases)
  {
    os << " " << alias.Name << " (" << Schemes[alias.Scheme].Name << ")";
  }
  os << "\n";
}
