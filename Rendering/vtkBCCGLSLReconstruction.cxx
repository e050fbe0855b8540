#include "vtkBCCGLSLReconstruction.h"

#include "vtkBCCInterpolatorFactory.h"
#include "vtkBCCPrefilteredSplineInterpolator.h"
#include "vtkBCCQuinticBoxSplineInterpolator.h"
#include "vtkBCCTwoLatticeBSplineInterpolator.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleVectorKey.h"
#include "vtkInformationInformationVectorKey.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"
#include "vtkSetGet.h"

#include "vtkBCCLatticeSampling.h"
#include "vtkBCCReconstructionBoxSpline.h"
#include "vtkBCCReconstructionCosine.h"
#include "vtkBCCReconstructionThesis.h"
#include "vtkBCCReconstructionTwoLattice.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace
{
/**
 * The texture layout both sub-lattice uploads share (the shaders' bccFirstParity convention):
 * planes in doubled coordinates Z = k - extent[4] + p0, p0 the first plane's parity; sub-lattice
 * s holds Z = 2 m + s, m from First[s]; each sub-lattice is one block of Block planes (its
 * planes and `pad` more on each side), the two blocks stacked along z; dims the texture's size
 * (the image grown by `pad` along x and y).
 */
struct SubLatticeBlocks
{
  int FirstParity;
  int First[2];
  int Block;

  SubLatticeBlocks(const int extent[6], int pad, int dims[3])
  {
    const int nz = extent[5] - extent[4] + 1;
    this->FirstParity = extent[4] & 1;
    int planes = 0;
    for (int s = 0; s < 2; ++s)
    {
      this->First[s] = (this->FirstParity - s + 1) >> 1;
      const int last = (nz - 1 + this->FirstParity - s) >> 1;
      planes = std::max(planes, last - this->First[s] + 1);
    }
    this->Block = planes + 2 * pad;
    dims[0] = extent[1] - extent[0] + 1 + 2 * pad;
    dims[1] = extent[3] - extent[2] + 1 + 2 * pad;
    dims[2] = 2 * this->Block;
  }
};

/**
 * The coefficients of `spline` (initialised on the BCC volume of `extent`) in the sub-lattice
 * layout of SubLatticeBlocks with `pad` sites of padding, times `scale`: the padding holds the
 * spline's own coefficients there (its boundary extension), so the texture reconstructs what
 * the CPU evaluator does up to the padding. False when the spline has no coefficients.
 */
bool FillSubLatticeBlocks(vtkBCCPrefilteredSplineInterpolator* spline, const int extent[6],
  int pad, float scale, vtkFloatArray* texels, int dims[3])
{
  const SubLatticeBlocks blocks(extent, pad, dims);
  const int p0 = blocks.FirstParity, block = blocks.Block;
  const int* first = blocks.First;
  // Every stored site: the image's extent grown by `pad` along x and y and by the planes the
  // blocks reach along z (the rest of the interpolator's padding repeats its last values).
  const int grown[6] = { extent[0] - pad, extent[1] + pad, extent[2] - pad, extent[3] + pad,
    extent[4] - p0 + 2 * (std::min(first[0], first[1]) - pad) - 1,
    extent[4] - p0 + 2 * (std::max(first[0], first[1]) + block - pad) + 1 };
  vtkNew<vtkFloatArray> coefficients;
  if (!spline->GetCoefficients(grown, coefficients))
  {
    return false;
  }
  const float* in = coefficients->GetPointer(0);
  const vtkIdType gx = grown[1] - grown[0] + 1, gy = grown[3] - grown[2] + 1;
  texels->SetNumberOfComponents(1);
  texels->SetNumberOfTuples(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);
  float* out = texels->GetPointer(0);
  for (int z = 0; z < dims[2]; ++z)
  {
    const int s = z < block ? 0 : 1;
    const int k = extent[4] - p0 + 2 * (z - s * block - pad + first[s]) + s;
    for (int y = 0; y < dims[1]; ++y)
    {
      const float* row = in + ((k - grown[4]) * gy + y) * gx;
      for (int x = 0; x < dims[0]; ++x)
      {
        *out++ = scale * row[x];
      }
    }
  }
  texels->Modified();
  return true;
}

/**
 * The paired layout of vtkBCCReconstructionBoxSpline.glsl (BCC_BOX_SPLINE_PAIRED) for the BCC
 * volume of `extent` with `pad` sites of padding: texel (x, y, z) holds the even site of plane
 * Z = 2 (z - pad + First0) and its partner in plane Z - 1 at the same (x, y), the padding
 * reaching `pad` sites beyond the last plane of both sub-lattices; dims the texture's size.
 */
struct PairedTexels
{
  int FirstParity;
  int First0;

  PairedTexels(const int extent[6], int pad, int dims[3])
  {
    const int nz = extent[5] - extent[4] + 1;
    this->FirstParity = extent[4] & 1;
    this->First0 = (this->FirstParity + 1) >> 1;
    // Z spans [p0, p0 + nz - 1]; the texel of z covers Z = 2 (z - pad + First0) and Z - 1.
    const int last = this->FirstParity + nz - 1;
    const int lastEven = last & ~1, lastOdd = (last & 1) ? last : last - 1;
    const int top = std::max(lastEven / 2, (lastOdd + 1) / 2) + 2 * pad - this->First0;
    dims[0] = extent[1] - extent[0] + 1 + 2 * pad;
    dims[1] = extent[3] - extent[2] + 1 + 2 * pad;
    dims[2] = top + 1;
  }
};

/**
 * The quintic's coefficients of `spline` (initialised on the BCC volume of `extent`) in the
 * paired layout with `pad` sites of padding (the spline's own coefficients there), each pair as
 * two 12-bit fixed-point values q_even + 4096 q_odd, coefficient = map[0] + map[1] q. False when
 * the spline has no coefficients.
 */
bool FillPairedTexels(vtkBCCPrefilteredSplineInterpolator* spline, const int extent[6], int pad,
  vtkFloatArray* texels, int dims[3], float map[2])
{
  const PairedTexels pairs(extent, pad, dims);
  const int p0 = pairs.FirstParity;
  // Storage plane of Z: k = extent[4] - p0 + Z.
  const int zLow = 2 * (pairs.First0 - pad) - 1, zHigh = 2 * (dims[2] - 1 - pad + pairs.First0);
  const int grown[6] = { extent[0] - pad, extent[1] + pad, extent[2] - pad, extent[3] + pad,
    extent[4] - p0 + zLow, extent[4] - p0 + zHigh };
  vtkNew<vtkFloatArray> coefficients;
  if (!spline->GetCoefficients(grown, coefficients))
  {
    return false;
  }
  const float* in = coefficients->GetPointer(0);
  const vtkIdType count = coefficients->GetNumberOfValues();
  float low = count ? in[0] : 0.0f, high = low;
  for (vtkIdType i = 0; i < count; ++i)
  {
    low = std::min(low, in[i]);
    high = std::max(high, in[i]);
  }
  const double step = high > low ? (static_cast<double>(high) - low) / 4095.0 : 1.0;
  map[0] = low;
  map[1] = static_cast<float>(step);
  const auto quantise = [&](float c)
  {
    const double q = std::floor((static_cast<double>(c) - low) / step + 0.5);
    return std::min(4095.0, std::max(0.0, q));
  };
  const vtkIdType gx = grown[1] - grown[0] + 1, gy = grown[3] - grown[2] + 1;
  texels->SetNumberOfComponents(1);
  texels->SetNumberOfTuples(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);
  float* out = texels->GetPointer(0);
  for (int z = 0; z < dims[2]; ++z)
  {
    const int even = 2 * (z - pad + pairs.First0) - zLow; // planes of the grown block
    const float* evenRow = in + static_cast<vtkIdType>(even) * gy * gx;
    const float* oddRow = evenRow - gy * gx;
    for (vtkIdType xy = 0; xy < gx * gy; ++xy)
    {
      *out++ = static_cast<float>(quantise(evenRow[xy]) + 4096.0 * quantise(oddRow[xy]));
    }
  }
  texels->Modified();
  return true;
}
} // namespace

//------------------------------------------------------------------------------
int vtkBCCGLSLReconstruction::SchemeNumber(int scheme)
{
  switch (scheme)
  {
    case vtkBCCInterpolatorFactory::NEAREST:
      return Nearest;
    case vtkBCCInterpolatorFactory::ALTERNATING_SHEARED_TRILINEAR:
      return AlternatingShearedTrilinear;
    case vtkBCCInterpolatorFactory::BARYCENTRIC:
      return Barycentric;
    case vtkBCCInterpolatorFactory::TRILINEAR_2:
      return Trilinear2;
    case vtkBCCInterpolatorFactory::COSINE_BSPLINE:
      return CosineBSpline;
    case vtkBCCInterpolatorFactory::QUINTIC_BOX_SPLINE:
      return QuinticBoxSpline;
    case vtkBCCInterpolatorFactory::TWO_LATTICE_CUBIC_BSPLINE:
      return TwoLatticeCubicBSpline;
    default:
      return NoScheme;
  }
}

//------------------------------------------------------------------------------
const char* vtkBCCGLSLReconstruction::SupportedNames()
{
  return "nearest, alternating-sheared-trilinear, barycentric, trilinear-2, cosine-bspline, "
         "quintic-box-spline, two-lattice-cubic-bspline";
}

//------------------------------------------------------------------------------
std::string vtkBCCGLSLReconstruction::Defines(int glslScheme, bool hardwareFiltering)
{
  std::ostringstream code;
  for (const SchemeName& entry : SchemeNames)
  {
    code << "#define BCC_SCHEME_" << entry.Name << " " << entry.Scheme << "\n";
  }
  code << "#define BCC_SCHEME " << glslScheme << "\n#define BCC_HARDWARE_FILTERING "
       << (hardwareFiltering ? 1 : 0) << "\n";
  return code.str();
}

//------------------------------------------------------------------------------
std::string vtkBCCGLSLReconstruction::Library(
  int scheme, bool hardwareFiltering, int boxSplineForm)
{
  const int number = SchemeNumber(scheme);
  if (number == NoScheme)
  {
    return std::string();
  }
  const char* family = number == CosineBSpline ? vtkBCCReconstructionCosine
    : number == QuinticBoxSpline               ? vtkBCCReconstructionBoxSpline
    : number == TwoLatticeCubicBSpline         ? vtkBCCReconstructionTwoLattice
                                               : vtkBCCReconstructionThesis;
  std::ostringstream code;
  code << Defines(number, hardwareFiltering)
       << (number == TwoLatticeCubicBSpline
              ? "#define BCC_TWO_LATTICE_PAD " + std::to_string(TwoLatticePadding) + "\n"
              : std::string())
       << (number == QuinticBoxSpline
              ? "#define BCC_BOX_SPLINE_PAD " + std::to_string(BoxSplinePadding) + "\n"
              : std::string())
       << (number == QuinticBoxSpline && boxSplineForm != BoxSplineSampleLayout
              ? std::string("#define BCC_BOX_SPLINE_SUB_LATTICES 1\n#define BCC_BOX_SPLINE_LINEAR_FETCHES ") +
                (boxSplineForm == BoxSplineLinearFetches ? "1\n" : "0\n") +
                "#define BCC_BOX_SPLINE_PAIRED " +
                (boxSplineForm == BoxSplineTexelFetches ? "1\n" : "0\n")
              : std::string())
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
bool vtkBCCGLSLReconstruction::BoxSplineCoefficients(vtkImageData* image,
  vtkDataArray* scalars, vtkFloatArray* coefficients, vtkCommand* progress,
  vtkFloatArray* texels, int dims[3], int form, float map[2])
{
  vtkNew<vtkImageData> samples;
  samples->ShallowCopy(image);
  samples->GetPointData()->SetScalars(scalars);
  vtkNew<vtkBCCQuinticBoxSplineInterpolator> spline;
  spline->SetPrefilterToInterpolating();
  if (progress)
  {
    spline->AddObserver(vtkCommand::ProgressEvent, progress);
  }
  if (!spline->Initialize(samples) ||
    !spline->GetCoefficients(image->GetExtent(), coefficients) ||
    coefficients->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    return false;
  }
  if (!texels)
  {
    return true;
  }
  if (form == BoxSplineTexelFetches)
  {
    float unused[2];
    return FillPairedTexels(
      spline, image->GetExtent(), BoxSplinePadding, texels, dims, map ? map : unused);
  }
  if (map)
  {
    map[0] = 0.0f;
    map[1] = 1.0f;
  }
  if (form == BoxSplineSampleLayout)
  {
    // The samples' layout grown by the padding (2 P planes along z keep the planes' parity).
    int grown[6];
    std::copy_n(image->GetExtent(), 6, grown);
    for (int a = 0; a < 3; ++a)
    {
      const int pad = (a == 2 ? 2 : 1) * BoxSplinePadding;
      grown[2 * a] -= pad;
      grown[2 * a + 1] += pad;
      dims[a] = grown[2 * a + 1] - grown[2 * a] + 1;
    }
    return spline->GetCoefficients(grown, texels);
  }
  return FillSubLatticeBlocks(spline, image->GetExtent(), BoxSplinePadding, 1.0f, texels, dims);
}

//------------------------------------------------------------------------------
void vtkBCCGLSLReconstruction::SubLatticeTextureDims(vtkImageData* image, int padding, int dims[3])
{
  const SubLatticeBlocks blocks(image->GetExtent(), padding, dims);
}

//------------------------------------------------------------------------------
void vtkBCCGLSLReconstruction::BoxSplineTextureDims(vtkImageData* image, int form, int dims[3])
{
  if (form == BoxSplineTexelFetches)
  {
    const PairedTexels pairs(image->GetExtent(), BoxSplinePadding, dims);
  }
  else if (form == BoxSplineLinearFetches)
  {
    const SubLatticeBlocks blocks(image->GetExtent(), BoxSplinePadding, dims);
  }
  else
  {
    image->GetDimensions(dims);
    dims[0] += 2 * BoxSplinePadding;
    dims[1] += 2 * BoxSplinePadding;
    dims[2] += 4 * BoxSplinePadding;
  }
}

//------------------------------------------------------------------------------
bool vtkBCCGLSLReconstruction::TwoLatticeCoefficients(vtkImageData* image,
  vtkDataArray* scalars, vtkFloatArray* texels, int dims[3], vtkCommand* progress)
{
  vtkNew<vtkImageData> samples;
  samples->ShallowCopy(image);
  samples->GetPointData()->SetScalars(scalars);
  vtkNew<vtkBCCTwoLatticeBSplineInterpolator> spline;
  if (progress)
  {
    spline->AddObserver(vtkCommand::ProgressEvent, progress);
  }
  if (!spline->Initialize(samples))
  {
    return false;
  }
  return FillSubLatticeBlocks(
    spline, image->GetExtent(), TwoLatticePadding, 2.0f, texels, dims);
}

//------------------------------------------------------------------------------
bool vtkBCCGLSLReconstruction::TwoLatticeWindows(
  vtkFloatArray* texels, const int dims[3], vtkFloatArray* windows)
{
  const vtkIdType plane = static_cast<vtkIdType>(dims[0]) * dims[1];
  if (!texels || !windows || dims[0] < 1 || dims[1] < 1 || dims[2] < 2 || dims[2] % 2 != 0 ||
    texels->GetNumberOfComponents() != 1 || texels->GetNumberOfTuples() != plane * dims[2])
  {
    return false;
  }
  const int block = dims[2] / 2;
  windows->SetNumberOfComponents(4);
  windows->SetNumberOfTuples(plane * dims[2]);
  const float* in = texels->GetPointer(0);
  float* out = windows->GetPointer(0);
  for (int z = 0; z < dims[2]; ++z)
  {
    const int s = z / block, m = z - s * block;
    const float* rows[4];
    for (int c = 0; c < 4; ++c)
    {
      rows[c] = in + (std::min(block - 1, std::max(0, m + c - 1)) + s * block) * plane;
    }
    for (vtkIdType xy = 0; xy < plane; ++xy)
    {
      for (int c = 0; c < 4; ++c)
      {
        *out++ = rows[c][xy];
      }
    }
  }
  windows->Modified();
  return true;
}

//------------------------------------------------------------------------------
void vtkBCCGLSLReconstruction::ReportSampleRange(vtkDataArray* coefficients, vtkDataArray* samples)
{
  double range[2];
  samples->GetFiniteRange(range, 0);
  if (!(range[0] <= range[1]))
  {
    return; // no finite sample: keep the coefficients' own (empty) range
  }
  vtkInformation* info = coefficients->GetInformation();
  for (vtkInformationInformationVectorKey* key :
    { vtkDataArray::PER_COMPONENT(), vtkDataArray::PER_FINITE_COMPONENT() })
  {
    vtkNew<vtkInformationVector> components;
    components->SetNumberOfInformationObjects(1);
    components->GetInformationObject(0)->Set(vtkDataArray::COMPONENT_RANGE(), range, 2);
    info->Set(key, components);
  }
}
