// Tests vtkBCCResampleFromCartesian and vtkBCCResampleToCartesian:
// trilinear exactness on linear fields (any spacing/origin, integer inputs,
// several components), cubic B-spline interpolation (reproduces the samples,
// exact on quadratics away from the boundary), the default 64^3 -> 45x45x90
// sizing on Fuel, barycentric exactness on linear BCC fields and the
// nearest-sample fallback, a round-trip error bound, non-finite samples, and
// refusal of wrong inputs.
#include "BCCTestUtilities.h"

#include "vtkBCCAnalyticField.h"
#include "vtkBCCAnalyticSource.h"
#include "vtkBCCImageData.h"
#include "vtkBCCResampleFromCartesian.h"
#include "vtkBCCResampleToCartesian.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkPointData.h"
#include "vtkShortArray.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace
{
class ErrorCounter : public vtkCommand
{
public:
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  int Count = 0;
};

using Field = std::function<double(const double x[3], int component)>;

// A Cartesian image with `components` components of type `array`'s type.
vtkSmartPointer<vtkImageData> MakeImage(const int dims[3], const double origin[3],
  const double spacing[3], vtkDataArray* array, int components, const Field& f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->SetOrigin(origin[0], origin[1], origin[2]);
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  array->SetName("values");
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    double x[3];
    image->GetPoint(id, x);
    for (int c = 0; c < components; ++c)
    {
      array->SetComponent(id, c, f(x, c));
    }
  }
  image->GetPointData()->SetScalars(array);
  return image;
}

// Largest |output - f(position)| / scale over all BCC samples (GetPoint of
// the vtkBCCImageData, independent of the filter's own position code).
double MaxError(vtkImageData* output, const Field& f, int components, double scale,
  const std::function<bool(const double x[3])>& use = nullptr)
{
  vtkDataArray* values = output->GetPointData()->GetScalars();
  double worst = 0;
  for (vtkIdType id = 0; id < output->GetNumberOfPoints(); ++id)
  {
    double x[3];
    output->GetPoint(id, x);
    if (use && !use(x))
    {
      continue;
    }
    for (int c = 0; c < components; ++c)
    {
      worst = std::max(worst, std::abs(values->GetComponent(id, c) - f(x, c)) / scale);
    }
  }
  return worst;
}

bool InsideBox(const double x[3], const double bounds[6], double tol = 1e-9)
{
  for (int a = 0; a < 3; ++a)
  {
    if (x[a] < bounds[2 * a] - tol || x[a] > bounds[2 * a + 1] + tol)
    {
      return false;
    }
  }
  return true;
}

void TestTrilinearExact()
{
  const int dims[3] = { 20, 17, 23 };
  const double origin[3] = { -3.0, 1.5, 2.0 };
  const double spacing[3] = { 0.5, 0.25, 0.75 };
  Field linear = [](const double x[3], int c) {
    return (c + 1) * 2.0 * x[0] - 3.0 * x[1] + (0.5 - c) * x[2] + 7.0 + c;
  };
  vtkNew<vtkDoubleArray> doubles;
  auto image = MakeImage(dims, origin, spacing, doubles, 3, linear);
  vtkNew<vtkBCCResampleFromCartesian> resample;
  resample->SetInputData(image);
  resample->SetOutputScalarTypeToDouble();
  resample->Update();
  auto* bcc = vtkBCCImageData::SafeDownCast(resample->GetOutput());
  BCC_CHECK(bcc != nullptr);
  BCC_CHECK(bcc->GetPointData()->GetScalars()->GetNumberOfComponents() == 3);
  BCC_CHECK(std::string(bcc->GetPointData()->GetScalars()->GetName()) == "values");
  const double* o = bcc->GetOrigin();
  BCC_CHECK(o[0] == origin[0] && o[1] == origin[1] && o[2] == origin[2]);
  const double* s = bcc->GetSpacing();
  BCC_CHECK(std::abs(s[0] - std::sqrt(2.0) * 0.5) < 1e-12);
  BCC_CHECK(std::abs(s[2] - std::sqrt(2.0) * 0.75 / 2) < 1e-12);
  double inBounds[6], outBounds[6];
  image->GetBounds(inBounds);
  bcc->GetBounds(outBounds);
  for (int a = 0; a < 3; ++a)
  {
    BCC_CHECK(outBounds[2 * a] >= inBounds[2 * a] && outBounds[2 * a + 1] <= inBounds[2 * a + 1]);
  }
  double scale = 0;
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    scale = std::max(scale, std::abs(doubles->GetComponent(id, 0)));
  }
  const double err = MaxError(bcc, linear, 3, scale);
  std::printf("  trilinear on a linear field (double): max relative error %.3g\n", err);
  BCC_CHECK(err < 1e-12);

  resample->SetOutputScalarTypeToFloat();
  resample->Update();
  BCC_CHECK(resample->GetOutput()->GetPointData()->GetScalars()->GetDataType() == VTK_FLOAT);
  BCC_CHECK(MaxError(resample->GetOutput(), linear, 3, scale) < 1e-6);

  // Explicit dimensions fill the box.
  resample->SetSizeModeToDimensions();
  resample->SetOutputDimensions(7, 9, 12);
  resample->SetOutputScalarTypeToDouble();
  resample->Update();
  int od[3];
  resample->GetOutput()->GetDimensions(od);
  BCC_CHECK(od[0] == 7 && od[1] == 9 && od[2] == 12);
  resample->GetOutput()->GetBounds(outBounds);
  for (int a = 0; a < 6; ++a)
  {
    BCC_CHECK(std::abs(outBounds[a] - inBounds[a]) < 1e-9);
  }
  BCC_CHECK(MaxError(resample->GetOutput(), linear, 3, scale) < 1e-12);
}

void TestIntegerInputs()
{
  // Linear in the index, hence exactly representable as integers.
  const int dims[3] = { 10, 10, 10 };
  const double origin[3] = { 5.0, -2.0, 1.0 };
  const double spacing[3] = { 2.0, 0.5, 1.0 };
  Field uchar = [&](const double x[3], int) {
    return (x[0] - origin[0]) / spacing[0] + 2 * (x[1] - origin[1]) / spacing[1] +
      3 * (x[2] - origin[2]) / spacing[2];
  };
  Field shorts = [&](const double x[3], int) {
    return 100 * (x[0] - origin[0]) / spacing[0] - 50 * (x[1] - origin[1]) / spacing[1] +
      7 * (x[2] - origin[2]) / spacing[2] - 200;
  };
  vtkNew<vtkUnsignedCharArray> bytes;
  vtkNew<vtkShortArray> words;
  auto byteImage = MakeImage(dims, origin, spacing, bytes, 1, uchar);
  auto wordImage = MakeImage(dims, origin, spacing, words, 1, shorts);
  for (int method = 0; method < 2; ++method)
  {
    vtkNew<vtkBCCResampleFromCartesian> resample;
    resample->SetMethod(method);
    resample->SetOutputScalarTypeToDouble();
    resample->SetInputData(byteImage);
    resample->Update();
    const double byteError = MaxError(resample->GetOutput(), uchar, 1, 54.0,
      [&](const double x[3]) { return method == 0 || (x[0] > 5 + 8 && x[0] < 5 + 10 && x[1] > 0 && x[1] < 0.5 && x[2] > 5 && x[2] < 6); });
    resample->SetInputData(wordImage);
    resample->Update();
    const double wordError = MaxError(resample->GetOutput(), shorts, 1, 1000.0,
      [&](const double x[3]) { return method == 0 || (x[0] > 5 + 8 && x[0] < 5 + 10 && x[1] > 0 && x[1] < 0.5 && x[2] > 5 && x[2] < 6); });
    std::printf("  %s, uchar / short input: max relative error %.3g / %.3g\n",
      method == 0 ? "trilinear" : "cubic B-spline (centre)", byteError, wordError);
    // Cubic B-spline: the centre is 4 samples from the border, where the
    // boundary's influence on a non-linear field is below 0.268^4 = 5e-3 of
    // its mismatch there; the trilinear result is exact everywhere.
    BCC_CHECK(byteError < (method == 0 ? 1e-12 : 1e-2));
    BCC_CHECK(wordError < (method == 0 ? 1e-12 : 1e-2));
  }
  // Same type as the input: rounded, clamped integers.
  vtkNew<vtkBCCResampleFromCartesian> resample;
  resample->SetInputData(byteImage);
  resample->SetOutputScalarTypeToInputType();
  resample->Update();
  vtkDataArray* out = resample->GetOutput()->GetPointData()->GetScalars();
  BCC_CHECK(out->GetDataType() == VTK_UNSIGNED_CHAR);
  BCC_CHECK(MaxError(resample->GetOutput(), uchar, 1, 1.0) <= 0.5);
}

void TestCubicBSpline(const std::string& dataDir)
{
  // Factor 2: every BCC sample is a grid point ((2i + p) h, (2j + p) h, k h),
  // where the interpolating spline must reproduce the Fuel samples.
  vtkNew<vtkNrrdReader> reader;
  reader->SetFileName((dataDir + "/fuel_64x64x64_uint8.nhdr").c_str());
  reader->Update();
  vtkImageData* fuel = reader->GetOutput();
  vtkNew<vtkBCCResampleFromCartesian> resample;
  resample->SetInputConnection(reader->GetOutputPort());
  resample->SetMethodToCubicBSpline();
  resample->SetSpacingFactor(2.0);
  resample->SetOutputScalarTypeToDouble();
  resample->Update();
  vtkImageData* bcc = resample->GetOutput();
  int dims[3];
  bcc->GetDimensions(dims);
  BCC_CHECK(dims[0] == 32 && dims[1] == 32 && dims[2] == 64);
  double worst = 0;
  for (vtkIdType id = 0; id < bcc->GetNumberOfPoints(); ++id)
  {
    double x[3];
    bcc->GetPoint(id, x);
    const vtkIdType cc = fuel->FindPoint(x);
    double y[3];
    fuel->GetPoint(cc, y);
    BCC_CHECK(std::abs(x[0] - y[0]) + std::abs(x[1] - y[1]) + std::abs(x[2] - y[2]) < 1e-12);
    worst = std::max(worst, std::abs(bcc->GetPointData()->GetScalars()->GetComponent(id, 0) -
                              fuel->GetPointData()->GetScalars()->GetComponent(cc, 0)));
  }
  std::printf("  cubic B-spline at grid points of Fuel: max abs deviation %.3g (of 255)\n", worst);
  BCC_CHECK(worst < 1e-9);

  // Exact on quadratics (indeed cubics) away from the boundary.
  const int qd[3] = { 40, 36, 44 };
  const double qo[3] = { -2.0, -1.0, 0.5 };
  const double qs[3] = { 0.1, 0.125, 0.075 };
  Field quadratic = [](const double x[3], int) {
    return 0.5 * x[0] * x[0] - x[1] * x[1] + 2 * x[2] * x[2] + x[0] * x[1] - 0.5 * x[1] * x[2] +
      0.3 * x[0] * x[2] + x[0] - 2 * x[2] + 3;
  };
  vtkNew<vtkDoubleArray> values;
  auto image = MakeImage(qd, qo, qs, values, 1, quadratic);
  resample->SetInputData(image);
  resample->SetSpacingFactor(std::sqrt(2.0));
  resample->Update();
  double box[6];
  image->GetBounds(box);
  const int margin = 12; // 0.268^12 = 1.4e-7 of the boundary mismatch
  auto interior = [&](const double x[3]) {
    for (int a = 0; a < 3; ++a)
    {
      if (x[a] < box[2 * a] + margin * qs[a] || x[a] > box[2 * a + 1] - margin * qs[a])
      {
        return false;
      }
    }
    return true;
  };
  const double range = 20.0;
  const double cubicError = MaxError(resample->GetOutput(), quadratic, 1, range, interior);
  resample->SetMethodToTrilinear();
  resample->Update();
  const double linearError = MaxError(resample->GetOutput(), quadratic, 1, range, interior);
  std::printf("  quadratic field, interior: cubic B-spline %.3g, trilinear %.3g (relative)\n",
    cubicError, linearError);
  BCC_CHECK(cubicError < 1e-6);
  BCC_CHECK(linearError > 1e-4); // the test discriminates
}

void TestFuelSizing(const std::string& dataDir)
{
  vtkNew<vtkNrrdReader> reader;
  reader->SetFileName((dataDir + "/fuel_64x64x64_uint8.nhdr").c_str());
  vtkNew<vtkBCCResampleFromCartesian> resample;
  resample->SetInputConnection(reader->GetOutputPort());
  for (int method = 0; method < 2; ++method)
  {
    resample->SetMethod(method);
    resample->Update();
    auto* bcc = vtkBCCImageData::SafeDownCast(resample->GetOutput());
    BCC_CHECK(bcc != nullptr);
    int dims[3];
    bcc->GetDimensions(dims);
    BCC_CHECK(dims[0] == 45 && dims[1] == 45 && dims[2] == 90);
    BCC_CHECK(bcc->IsTrueBCC());
    BCC_CHECK(std::abs(bcc->GetLatticeSpacing() - std::sqrt(2.0)) < 1e-12);
    double inBounds[6];
    reader->GetOutput()->GetBounds(inBounds);
    int outside = 0;
    for (vtkIdType id = 0; id < bcc->GetNumberOfPoints(); ++id)
    {
      double x[3];
      bcc->GetPoint(id, x);
      outside += !InsideBox(x, inBounds, 0.0);
    }
    BCC_CHECK(outside == 0);
    double range[2];
    bcc->GetPointData()->GetScalars()->GetRange(range);
    BCC_CHECK(range[0] >= (method == 0 ? 0.0 : -255.0) && range[1] <= (method == 0 ? 255.0 : 510.0));
  }
}

void TestBarycentric()
{
  vtkNew<vtkBCCAnalyticSource> source;
  source->SetFieldType(vtkBCCAnalyticField::LINEAR);
  source->GetField()->SetLinearCoefficients(1.5, -2.0, 0.75, 0.25);
  source->SetBounds(-1, 2, 0.5, 2, -1, 1);
  source->SetDimensions(12, 9, 19);
  source->SetOutputScalarTypeToDouble();
  vtkNew<vtkBCCResampleToCartesian> resample;
  resample->SetInputConnection(source->GetOutputPort());
  resample->SetOutputScalarTypeToDouble();
  resample->Update();
  vtkImageData* cc = resample->GetOutput();
  BCC_CHECK(vtkBCCImageData::SafeDownCast(cc) == nullptr);
  BCC_CHECK(!vtkBCCImageData::HasLatticeDescription(cc));
  auto* bcc = vtkBCCImageData::SafeDownCast(source->GetOutput());
  double bb[6], cb[6];
  bcc->GetBounds(bb);
  cc->GetBounds(cb);
  BCC_CHECK(cb[0] == bb[0] && cb[2] == bb[2] && cb[4] == bb[4]);
  BCC_CHECK(cb[1] <= bb[1] + 1e-9 && cb[3] <= bb[3] + 1e-9 && cb[5] <= bb[5] + 1e-9);
  double h[3];
  bcc->GetEquivalentCartesianSpacing(h);
  const double* s = cc->GetSpacing();
  BCC_CHECK(std::abs(s[0] - h[0]) < 1e-12 && std::abs(s[1] - h[1]) < 1e-12 && std::abs(s[2] - h[2]) < 1e-12);

  vtkBCCAnalyticField* field = source->GetField();
  int inside = 0, fallback = 0, badInside = 0, badFallback = 0, farFallback = 0;
  const double T = bcc->GetSpacing()[0];
  for (vtkIdType id = 0; id < cc->GetNumberOfPoints(); ++id)
  {
    double x[3];
    cc->GetPoint(id, x);
    vtkIdType ids[4];
    double w[4];
    const double value = cc->GetPointData()->GetScalars()->GetComponent(id, 0);
    if (bcc->FindTetrahedron(x, ids, w) >= 0)
    {
      ++inside;
      badInside += std::abs(value - field->Evaluate(x)) > 1e-11;
    }
    else
    {
      ++fallback;
      // Linear extrapolation from a tetrahedron inside: exact on a linear field.
      badFallback += std::abs(value - field->Evaluate(x)) > 1e-11;
      // Only the jagged boundary layer lies outside every tetrahedron.
      bool nearFace = false;
      for (int a = 0; a < 3; ++a)
      {
        nearFace |= x[a] < bb[2 * a] + T || x[a] > bb[2 * a + 1] - T;
      }
      farFallback += !nearFace;
    }
  }
  std::printf("  barycentric: %d points in tetrahedra (exact), %d extrapolated (exact)\n",
    inside, fallback);
  BCC_CHECK(badInside == 0);
  BCC_CHECK(badFallback == 0);
  BCC_CHECK(farFallback == 0);
  BCC_CHECK(inside > 2 * fallback);

  // NEAREST: every output is the value of the nearest sample.
  resample->SetMethodToNearest();
  resample->Update();
  int bad = 0;
  for (vtkIdType id = 0; id < cc->GetNumberOfPoints(); ++id)
  {
    double x[3];
    resample->GetOutput()->GetPoint(id, x);
    double y[3];
    bcc->GetPoint(bcc->FindPoint(x), y);
    bad += std::abs(resample->GetOutput()->GetPointData()->GetScalars()->GetComponent(id, 0) -
             field->Evaluate(y)) > 1e-12;
  }
  BCC_CHECK(bad == 0);

  // DIMENSIONS spans the bounds.
  resample->SetMethodToBarycentric();
  resample->SetSizeModeToDimensions();
  resample->SetOutputDimensions(5, 6, 7);
  resample->Update();
  resample->GetOutput()->GetBounds(cb);
  for (int a = 0; a < 6; ++a)
  {
    BCC_CHECK(std::abs(cb[a] - bb[a]) < 1e-12);
  }
}

void TestRoundTrip()
{
  // Gaussian blobs on CC 64^3 over [-1,1]^3 -> BCC (trilinear) -> CC
  // (barycentric), compared with the analytic field. Bound asserted:
  // |e| <= |e_trilinear| + |e_barycentric| (the barycentric weights are
  // convex, so stage-1 errors pass with factor <= 1), with the classical
  // linear-interpolation bounds |e_trilinear| <= h^2/8 (|f_xx| + |f_yy| +
  // |f_zz|) <= 3 h^2/8 M and |e_barycentric| <= R^2/2 M, M = max ||D^2 f||_2,
  // R = circumradius of the BCC Delaunay tetrahedron = sqrt(5)/4 T with
  // T = sqrt(2) h, so R^2 / 2 = 5/16 h^2. For a Gaussian a exp(-r^2/2s^2),
  // ||D^2 f||_2 <= a / s^2, so M <= sum_i a_i / s_i^2.
  vtkNew<vtkBCCAnalyticSource> source;
  source->SetLatticeToCartesian();
  source->SetDimensions(64, 64, 64);
  source->SetFieldType(vtkBCCAnalyticField::GAUSSIAN_BLOBS);
  source->SetOutputScalarTypeToDouble();
  vtkNew<vtkBCCResampleFromCartesian> toBCC;
  toBCC->SetInputConnection(source->GetOutputPort());
  toBCC->SetOutputScalarTypeToDouble();
  vtkNew<vtkBCCResampleToCartesian> toCC;
  toCC->SetInputConnection(toBCC->GetOutputPort());
  toCC->SetOutputScalarTypeToDouble();
  toCC->Update();
  vtkBCCAnalyticField* field = source->GetField();
  double M = 0;
  for (int k = 0; k < field->GetNumberOfBlobs(); ++k)
  {
    M += field->GetBlobAmplitude(k) / (field->GetBlobSigma(k) * field->GetBlobSigma(k));
  }
  const double h = 2.0 / 63.0;
  const double bound = (3.0 / 8.0 + 5.0 / 16.0) * h * h * M;
  auto* bcc = vtkBCCImageData::SafeDownCast(toBCC->GetOutput());
  vtkImageData* cc = toCC->GetOutput();
  double worst = 0, sum2 = 0;
  vtkIdType n = 0;
  for (vtkIdType id = 0; id < cc->GetNumberOfPoints(); ++id)
  {
    double x[3];
    cc->GetPoint(id, x);
    vtkIdType ids[4];
    double w[4];
    if (bcc->FindTetrahedron(x, ids, w) < 0)
    {
      continue; // nearest-sample fallback: no interpolation bound
    }
    const double e = std::abs(cc->GetPointData()->GetScalars()->GetComponent(id, 0) - field->Evaluate(x));
    worst = std::max(worst, e);
    sum2 += e * e;
    ++n;
  }
  const double rms = std::sqrt(sum2 / std::max<vtkIdType>(n, 1));
  std::printf("  round trip CC 64^3 -> BCC 45x45x90 -> CC: max %.3g, rms %.3g, bound %.3g (%lld points)\n",
    worst, rms, bound, static_cast<long long>(n));
  BCC_CHECK(n > 200000);
  BCC_CHECK(worst <= bound);
}

void TestNonFinite()
{
  // Trilinear: a NaN reaches exactly the outputs within one spacing of it.
  const int dims[3] = { 16, 16, 16 };
  const double origin[3] = { 0, 0, 0 };
  const double spacing[3] = { 1, 1, 1 };
  vtkNew<vtkDoubleArray> values;
  auto image = MakeImage(dims, origin, spacing, values, 1,
    [](const double x[3], int) { return x[0] + x[1] + x[2]; });
  const int nan[3] = { 7, 8, 9 };
  values->SetComponent(nan[0] + 16 * (nan[1] + 16 * nan[2]), 0, std::numeric_limits<double>::quiet_NaN());
  vtkNew<vtkBCCResampleFromCartesian> resample;
  resample->SetInputData(image);
  resample->Update();
  vtkImageData* bcc = resample->GetOutput();
  int wrong = 0, affected = 0;
  for (vtkIdType id = 0; id < bcc->GetNumberOfPoints(); ++id)
  {
    double x[3];
    bcc->GetPoint(id, x);
    const bool near = std::abs(x[0] - nan[0]) < 1 && std::abs(x[1] - nan[1]) < 1 && std::abs(x[2] - nan[2]) < 1;
    const bool finite = std::isfinite(bcc->GetPointData()->GetScalars()->GetComponent(id, 0));
    wrong += near == finite;
    affected += !finite;
  }
  std::printf("  trilinear: one NaN input affects %d of %lld outputs\n", affected,
    static_cast<long long>(bcc->GetNumberOfPoints()));
  BCC_CHECK(wrong == 0);
  BCC_CHECK(affected > 0 && affected < 20);

  // Barycentric: a NaN sample reaches the outputs that weight it.
  vtkNew<vtkBCCAnalyticSource> source;
  source->SetDimensions(10, 10, 20);
  source->SetFieldType(vtkBCCAnalyticField::LINEAR);
  source->Update();
  vtkNew<vtkBCCImageData> input;
  input->DeepCopy(source->GetOutput());
  const vtkIdType nanId = 5 + 10 * (4 + 10 * 9);
  input->GetPointData()->GetScalars()->SetComponent(nanId, 0, std::numeric_limits<double>::quiet_NaN());
  vtkNew<vtkBCCResampleToCartesian> back;
  back->SetInputData(input);
  back->Update();
  vtkImageData* cc = back->GetOutput();
  wrong = affected = 0;
  for (vtkIdType id = 0; id < cc->GetNumberOfPoints(); ++id)
  {
    double x[3];
    cc->GetPoint(id, x);
    vtkIdType ids[4];
    double w[4];
    bool weighted = false;
    if (input->FindTetrahedron(x, ids, w) >= 0)
    {
      for (int m = 0; m < 4; ++m)
      {
        weighted |= ids[m] == nanId && w[m] != 0;
      }
    }
    else
    {
      weighted = input->FindPoint(x) == nanId;
    }
    const bool finite = std::isfinite(cc->GetPointData()->GetScalars()->GetComponent(id, 0));
    wrong += weighted == finite;
    affected += !finite;
  }
  std::printf("  barycentric: one NaN sample affects %d of %lld outputs\n", affected,
    static_cast<long long>(cc->GetNumberOfPoints()));
  BCC_CHECK(wrong == 0);
  BCC_CHECK(affected > 0 && affected < 40);
}

void TestRefusals()
{
  auto expectError = [](vtkAlgorithm* filter, const char* what) {
    vtkNew<ErrorCounter> errors;
    filter->AddObserver(vtkCommand::ErrorEvent, errors);
    filter->Update();
    auto* out = vtkImageData::SafeDownCast(filter->GetOutputDataObject(0));
    const vtkIdType points = out ? out->GetNumberOfPoints() : 0;
    std::printf("  refused %s: %d error(s), %lld points\n", what, errors->Count,
      static_cast<long long>(points));
    BCC_CHECK(errors->Count > 0);
    BCC_CHECK(points == 0);
    filter->RemoveObserver(errors);
  };
  vtkNew<vtkBCCAnalyticSource> bccSource;
  bccSource->SetDimensions(6, 6, 12);
  bccSource->Update();
  const int dims[3] = { 6, 6, 6 };
  const double origin[3] = { 0, 0, 0 };
  const double spacing[3] = { 1, 1, 1 };
  vtkNew<vtkDoubleArray> values;
  auto cartesian = MakeImage(dims, origin, spacing, values, 1, [](const double x[3], int) { return x[0]; });
  {
    vtkNew<vtkBCCResampleFromCartesian> f;
    f->SetInputData(cartesian);
    f->Update();
    BCC_CHECK(f->GetOutput()->GetNumberOfPoints() > 0); // valid first, then refused
    f->SetInputData(bccSource->GetOutput());
    expectError(f, "BCC input to FromCartesian");
  }
  {
    vtkNew<vtkImageData> plain; // a plain image carrying the description
    plain->ShallowCopy(bccSource->GetOutput());
    vtkBCCImageData::AddLatticeDescription(plain);
    vtkNew<vtkBCCResampleFromCartesian> f;
    f->SetInputData(plain);
    expectError(f, "described BCC input to FromCartesian");
  }
  {
    vtkNew<vtkImageData> rotated;
    rotated->DeepCopy(cartesian);
    rotated->SetDirectionMatrix(0, -1, 0, 1, 0, 0, 0, 0, 1);
    vtkNew<vtkBCCResampleFromCartesian> f;
    f->SetInputData(rotated);
    expectError(f, "rotated input");
  }
  {
    vtkNew<vtkImageData> empty;
    empty->SetDimensions(6, 6, 6);
    vtkNew<vtkBCCResampleFromCartesian> f;
    f->SetInputData(empty);
    expectError(f, "input without scalars");
  }
  {
    const int flat[3] = { 6, 6, 1 };
    vtkNew<vtkDoubleArray> v;
    auto image = MakeImage(flat, origin, spacing, v, 1, [](const double x[3], int) { return x[0]; });
    vtkNew<vtkBCCResampleFromCartesian> f;
    f->SetInputData(image);
    expectError(f, "2D input");
  }
  {
    vtkNew<vtkBCCResampleFromCartesian> f;
    f->SetInputData(cartesian);
    f->SetSpacingFactor(0.0);
    expectError(f, "zero spacing factor");
  }
  {
    vtkNew<vtkBCCResampleFromCartesian> f;
    f->SetInputData(cartesian);
    f->SetOutputScalarType(VTK_INT);
    expectError(f, "bad output type");
  }
  {
    vtkNew<vtkBCCResampleToCartesian> f;
    f->SetInputData(bccSource->GetOutput());
    f->Update();
    BCC_CHECK(f->GetOutput()->GetNumberOfPoints() > 0);
    f->SetInputData(cartesian);
    expectError(f, "Cartesian input to ToCartesian");
  }
  {
    vtkNew<vtkBCCResampleToCartesian> f;
    f->SetInputData(bccSource->GetOutput());
    f->SetSpacingFactor(std::numeric_limits<double>::quiet_NaN());
    expectError(f, "NaN spacing factor");
  }
}
}

int main(int argc, char* argv[])
{
  const std::string dataDir = bcctest::DataDir(argc, argv);
  TestTrilinearExact();
  TestIntegerInputs();
  TestCubicBSpline(dataDir);
  TestFuelSizing(dataDir);
  TestBarycentric();
  TestRoundTrip();
  TestNonFinite();
  TestRefusals();
  return bcctest::Finish("TestBCCResample");
}
