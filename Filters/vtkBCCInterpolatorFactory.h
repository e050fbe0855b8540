/**
 * @class   vtkBCCInterpolatorFactory
 * @brief   creates the suite's reconstruction schemes by number or name
 *
 * One table, {name, class, mode} per scheme, that knows every scheme:
 * filters with a Scheme property (vtkBCCProbeFilter, vtkBCCResampleToCartesian,
 * vtkBCCGradientFilter, the ray caster), the report and Python use it, and
 * vtkBCCInterpolator::GetSchemeName() looks its name up here. The Scheme
 * numbers are stable (state files store them); Filters/README.md lists them
 * with their names and classes.
 *
 * A row may name a prefilter: GetScheme() returns it for an interpolator of
 * its class, mode and prefilter, and the class's row without a prefilter for
 * the others (a box spline with QUASI_INTERPOLATION is "quintic-box-spline").
 * Aliases are accepted wherever a name is looked up (GetSchemeFromName,
 * NewByName) and never returned: "alternative-sheared-trilinear" (the title
 * of thesis section 3.6) for "alternating-sheared-trilinear", with the enum
 * synonym ALTERNATIVE_SHEARED_TRILINEAR. New(scheme) and NewByName(name)
 * return a new object the caller owns, or nullptr with an error for an
 * unknown scheme.
 *
 * @sa vtkBCCInterpolator
 */
#ifndef vtkBCCInterpolatorFactory_h
#define vtkBCCInterpolatorFactory_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkObject.h"
#include "vtkWrappingHints.h" // For VTK_NEWINSTANCE

class vtkBCCInterpolator;

class VTKBCCFILTERS_EXPORT vtkBCCInterpolatorFactory : public vtkObject
{
public:
  static vtkBCCInterpolatorFactory* New();
  vtkTypeMacro(vtkBCCInterpolatorFactory, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Scheme
  {
    NEAREST = 0,
    BILINEAR,
    SIMPLIFIED_TRILINEAR,
    BILINEAR_SPATIAL,
    BARYCENTRIC,
    TRILINEAR_2,
    TRILINEAR_6,
    SHEARED_TRILINEAR,
    ALTERNATING_SHEARED_TRILINEAR,
    COSINE_BSPLINE,
    QUINTIC_BOX_SPLINE,
    CC_TRILINEAR,
    CC_CUBIC_BSPLINE,
    CC_CATMULL_ROM,
    QUINTIC_BOX_SPLINE_PROJECTION,
    QUINTIC_BOX_SPLINE_PROJECTION_FIR,
    CC_CUBIC_BSPLINE_PROJECTION,
    TWO_LATTICE_CUBIC_BSPLINE,
    NUMBER_OF_SCHEMES,
    /** Alias of ALTERNATING_SHEARED_TRILINEAR (its former name). */
    ALTERNATIVE_SHEARED_TRILINEAR = ALTERNATING_SHEARED_TRILINEAR
  };

  /**
   * A new interpolator for `scheme` (caller owns it); nullptr and an error
   * for a number outside [0, NUMBER_OF_SCHEMES).
   */
  VTK_NEWINSTANCE static vtkBCCInterpolator* New(int scheme);

  /**
   * A new interpolator for the scheme named `name` (a name or an alias);
   * nullptr and an error for an unknown name.
   */
  VTK_NEWINSTANCE static vtkBCCInterpolator* NewByName(const char* name);

  /**
   * A new interpolator of the same scheme as `interpolator` (its class,
   * mode and the row's prefilter; its other properties at their defaults); nullptr and an error for
   * an interpolator the table does not know.
   */
  VTK_NEWINSTANCE static vtkBCCInterpolator* NewLike(vtkBCCInterpolator* interpolator);

  /**
   * The name of `scheme`, or nullptr for a number outside the enum.
   */
  static const char* GetSchemeName(int scheme);

  /**
   * The number of `name` (case-sensitive; a name or an alias), or -1 for an
   * unknown name.
   */
  static int GetSchemeFromName(const char* name);

  /**
   * The number of the scheme `interpolator` implements (its class,
   * GetInterpolationMode() and prefilter: class doc), or -1 for nullptr or a
   * class the table does not know.
   */
  static int GetScheme(vtkBCCInterpolator* interpolator);

  ///@{
  /**
   * The aliases: former names still accepted by GetSchemeFromName and
   * NewByName, and the scheme each one names (nullptr / -1 outside
   * [0, GetNumberOfAliases())).
   */
  static int GetNumberOfAliases();
  static const char* GetAlias(int alias);
  static int GetAliasScheme(int alias);
  ///@}

  /**
   * True for the schemes defined on BCC volumes (GetRequiresBCC()), false
   * for the Cartesian ones (CC_*) and for numbers outside the enum.
   */
  static bool IsBCCScheme(int scheme);

  static int GetNumberOfSchemes() { return NUMBER_OF_SCHEMES; }

protected:
  vtkBCCInterpolatorFactory();
  ~vtkBCCInterpolatorFactory() override;

private:
  vtkBCCInterpolatorFactory(const vtkBCCInterpolatorFactory&) = delete;
  void operator=(const vtkBCCInterpolatorFactory&) = delete;
};

#endif
