#include "vtkBCCGLSLReconstruction.h"

#include "vtkBCCInterpolatorFactory.h"
#include "vtkBCCQuinticBoxSplineInterpolator.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkSetGet.h"

#include "vtkBCCLatticeSampling.h"
#include "vtkBCCReconstructionBoxSpline.h"
#include "vtkBCCReconstructionCosine.h"
#include "vtkBCCReconstructionThesis.h"

#include <sstream>

//------------------------------------------------------------------------------
int vtkBCCGLSLReconstruction::SchemeNumber(int scheme)
{
  switch (scheme)
  {
    case vtkBCCInterpolatorFactory::NEAREST:
      return 1;
    case vtkBCCInterpolatorFactory::ALTERNATING_SHEARED_TRILINEAR:
      return 2;
    case vtkBCCInterpolatorFactory::BARYCENTRIC:
      return 3;
    case vtkBCCInterpolatorFactory::TRILINEAR_2:
      return 4;
    case vtkBCCInterpolatorFactory::COSINE_BSPLINE:
      return 5;
    case vtkBCCInterpolatorFactory::QUINTIC_BOX_SPLINE:
      return 6;
    default:
      return 0;
  }
}

//------------------------------------------------------------------------------
const char* vtkBCCGLSLReconstruction::SupportedNames()
{
  return "nearest, alternating-sheared-trilinear, barycentric, trilinear-2, cosine-bspline, "
         "quintic-box-spline";
}

//------------------------------------------------------------------------------
std::string vtkBCCGLSLReconstruction::Library(int scheme, bool hardwareFiltering)
{
  const int number = SchemeNumber(scheme);
  if (number == 0)
  {
    return std::string();
  }
  const char* family = number == 5 ? vtkBCCReconstructionCosine
    : number == 6                  ? vtkBCCReconstructionBoxSpline
                                   : vtkBCCReconstructionThesis;
  std::ostringstream code;
  code << "#define BCC_SCHEME " << number << "\n#define BCC_HARDWARE_FILTERING "
       << (hardwareFiltering ? 1 : 0) << "\n"
       << vtkBCCLatticeSampling << "\n"
       << family << "\n";
  return code.str();
}

//------------------------------------------------------------------------------
int vtkBCCGLSLReconstruction::SchemeFromName(vtkObject* reporter, const char* name)
{
  const int scheme = vtkBCCInterpolatorFactory::GetSchemeFromName(name);
  if (scheme < 0)
  {
    vtkErrorWithObjectMacro(
      reporter, "Unknown reconstruction scheme '" << (name ? name : "(null)") << "'.");
  }
  return scheme;
}

//------------------------------------------------------------------------------
bool vtkBCCGLSLReconstruction::BoxSplineCoefficients(
  vtkImageData* image, vtkDataArray* scalars, vtkFloatArray* coefficients)
{
  vtkNew<vtkImageData> samples;
  samples->ShallowCopy(image);
  samples->GetPointData()->SetScalars(scalars);
  vtkNew<vtkBCCQuinticBoxSplineInterpolator> spline;
  spline->SetPrefilterToInterpolating();
  return spline->Initialize(samples) &&
    spline->GetCoefficients(image->GetExtent(), coefficients) &&
    coefficients->GetNumberOfTuples() == image->GetNumberOfPoints();
}
