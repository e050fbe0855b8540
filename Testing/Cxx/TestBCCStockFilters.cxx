// Stock VTK filters on BCC volumes, with vtkBCCPipelineGuard installed:
// each one either gives a correct result (the real property is asserted) or
// is refused with the guard's error and an empty output. Without the guard,
// vtkContourFilter is shown to place its points on the Cartesian grid, which
// is why the guard exists.
#include "BCCTestUtilities.h"

#include "vtkBCCImageData.h"
#include "vtkBCCImageDataToUnstructuredGrid.h"
#include "vtkBCCPipelineGuard.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCommand.h"
#include "vtkCompositeDataPipeline.h"
#include "vtkContourFilter.h"
#include "vtkCutter.h"
#include "vtkDataArray.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFlyingEdges3D.h"
#include "vtkGeometryFilter.h"
#include "vtkGradientFilter.h"
#include "vtkIdList.h"
#include "vtkImageDataGeometryFilter.h"
#include "vtkImageGaussianSmooth.h"
#include "vtkImageReslice.h"
#include "vtkMarchingCubes.h"
#include "vtkMath.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkOutlineFilter.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkPointDataToCellData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProbeFilter.h"
#include "vtkResampleToImage.h"
#include "vtkSmartPointer.h"
#include "vtkSphere.h"
#include "vtkSynchronizedTemplates3D.h"
#include "vtkThreshold.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

namespace
{
const double SphereRadius = 0.6;

double Linear(const double x[3])
{
  return 0.5 + 1.5 * x[0] - 2.0 * x[1] + 0.75 * x[2];
}

// A true BCC n x n x 2n volume filling [-1,1]^3 with two point arrays:
// "radius" = |x| (active scalars) and "linear" = Linear(x).
vtkSmartPointer<vtkBCCImageData> MakeVolume(int n)
{
  auto image = vtkSmartPointer<vtkBCCImageData>::New();
  const double T = 2.0 / (n - 0.5);
  image->SetExtent(0, n - 1, 0, n - 1, 0, 2 * n - 1);
  image->SetOrigin(-1.0, -1.0, -1.0);
  image->SetSpacing(T, T, T / 2.0);
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("radius");
  radius->SetNumberOfTuples(image->GetNumberOfPoints());
  vtkNew<vtkDoubleArray> linear;
  linear->SetName("linear");
  linear->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    double x[3];
    image->GetPoint(id, x);
    radius->SetValue(id, vtkMath::Norm(x));
    linear->SetValue(id, Linear(x));
  }
  image->GetPointData()->SetScalars(radius);
  image->GetPointData()->AddArray(linear);
  return image;
}

// Records the error events of an algorithm, with their text.
struct ErrorRecorder
{
  int Errors = 0;
  std::string Last;
  vtkNew<vtkCallbackCommand> Command;
  ErrorRecorder()
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback(&ErrorRecorder::Callback);
  }
  void Watch(vtkObject* object) { object->AddObserver(vtkCommand::ErrorEvent, this->Command); }
  bool SawGuard() const
  {
    return this->Errors > 0 &&
      this->Last.find("would treat the samples of a BCC lattice as Cartesian") !=
      std::string::npos;
  }
  static void Callback(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<ErrorRecorder*>(clientData);
    ++self->Errors;
    self->Last = callData ? static_cast<const char*>(callData) : "";
  }
};

// Runs `algorithm` and checks that the guard refused it with its error.
void ExpectRefused(vtkAlgorithm* algorithm, const char* what)
{
  ErrorRecorder errors;
  errors.Watch(algorithm);
  algorithm->Update();
  std::printf("%s: %s\n", what, errors.Last.c_str());
  BCC_CHECK(errors.SawGuard());
  BCC_CHECK(errors.Last.find(algorithm->GetClassName()) != std::string::npos);
  auto* output = vtkDataSet::SafeDownCast(algorithm->GetOutputDataObject(0));
  BCC_CHECK(output && output->GetNumberOfPoints() == 0 && output->GetNumberOfCells() == 0);
}

// Largest distance of a point set to the lattice sample nearest to it.
double MaxDistanceToSamples(vtkDataSet* points, vtkBCCImageData* image)
{
  double worst = 0.0;
  for (vtkIdType id = 0; id < points->GetNumberOfPoints(); ++id)
  {
    double x[3], s[3];
    points->GetPoint(id, x);
    const vtkIdType nearest = image->FindPoint(x);
    if (nearest < 0)
    {
      return VTK_DOUBLE_MAX;
    }
    image->GetPoint(nearest, s);
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(x, s)));
  }
  return worst;
}

// Range of |x| over the points of a data set.
void RadiusRange(vtkDataSet* data, double& lo, double& hi)
{
  lo = VTK_DOUBLE_MAX;
  hi = 0.0;
  for (vtkIdType id = 0; id < data->GetNumberOfPoints(); ++id)
  {
    double x[3];
    data->GetPoint(id, x);
    lo = std::min(lo, vtkMath::Norm(x));
    hi = std::max(hi, vtkMath::Norm(x));
  }
}

// True when x has at least two coordinates on the nodes of the Cartesian
// grid (origin + integer * spacing) that the image's extent would describe.
bool OnCartesianGridLine(const double x[3], vtkImageData* image)
{
  int onNodes = 0;
  for (int a = 0; a < 3; ++a)
  {
    const double u = (x[a] - image->GetOrigin()[a]) / image->GetSpacing()[a];
    onNodes += std::abs(u - std::round(u)) < 1e-5; // single-precision output points
  }
  return onNodes >= 2;
}

// Without the guard: vtkContourFilter runs synchronized templates on the
// Cartesian reading of the extent.
void CheckUnguardedContourIsCartesian(vtkBCCImageData* image, double meshError)
{
  BCC_CHECK(!vtkBCCPipelineGuard::IsInstalled());
  vtkNew<vtkContourFilter> contour;
  BCC_CHECK(!contour->GetExecutive()->IsA("vtkBCCPipelineGuard"));
  contour->SetInputData(image);
  contour->SetValue(0, SphereRadius);
  contour->Update();
  vtkPolyData* surface = contour->GetOutput();
  BCC_CHECK(surface->GetNumberOfPoints() > 100);
  int cartesian = 0;
  for (vtkIdType id = 0; id < surface->GetNumberOfPoints(); ++id)
  {
    double x[3];
    surface->GetPoint(id, x);
    cartesian += OnCartesianGridLine(x, image);
  }
  double lo, hi;
  RadiusRange(surface, lo, hi);
  const double error = std::max(SphereRadius - lo, hi - SphereRadius);
  std::printf("unguarded vtkContourFilter: %d of %lld points on Cartesian grid lines, radius "
              "error %.4f (tetrahedral mesh: %.4f)\n",
    cartesian, static_cast<long long>(surface->GetNumberOfPoints()), error, meshError);
  BCC_CHECK(cartesian == surface->GetNumberOfPoints());
  BCC_CHECK(error > 5.0 * meshError);
}

// The guard's rule, without data.
void CheckRules()
{
  auto refused = [](vtkAlgorithm* a, int port) {
    return vtkBCCPipelineGuard::GetCartesianOnlyReason(a, port) != nullptr;
  };
  vtkNew<vtkContourFilter> contour;
  vtkNew<vtkCutter> cutter;
  vtkNew<vtkDataSetSurfaceFilter> surface;
  vtkNew<vtkGeometryFilter> geometry;
  vtkNew<vtkProbeFilter> probe;
  vtkNew<vtkMarchingCubes> marching;
  vtkNew<vtkFlyingEdges3D> flying;
  vtkNew<vtkSynchronizedTemplates3D> templates;
  vtkNew<vtkImageDataGeometryFilter> imageGeometry;
  vtkNew<vtkGradientFilter> gradient;
  vtkNew<vtkResampleToImage> resample;
  vtkNew<vtkImageReslice> reslice;
  vtkNew<vtkImageGaussianSmooth> smooth;
  for (vtkAlgorithm* a : std::initializer_list<vtkAlgorithm*>{ contour, cutter, surface, geometry,
         probe, marching, flying, templates, imageGeometry, gradient, resample, reslice, smooth })
  {
    BCC_CHECK(refused(a, 0));
  }
  BCC_CHECK(!refused(probe, 1)); // a BCC source is probed through FindCell
  vtkNew<vtkThreshold> threshold;
  vtkNew<vtkOutlineFilter> outline;
  vtkNew<vtkPointDataToCellData> p2c;
  vtkNew<vtkXMLImageDataWriter> writer;
  vtkNew<vtkBCCImageDataToUnstructuredGrid> convert;
  for (vtkAlgorithm* a :
    std::initializer_list<vtkAlgorithm*>{ threshold, outline, p2c, writer, convert })
  {
    BCC_CHECK(!refused(a, 0));
  }
  BCC_CHECK(!refused(nullptr, 0));
}
}

int main(int argc, char* argv[])
{
  std::setvbuf(stdout, nullptr, _IONBF, 0);
  const int n = 24;
  auto image = MakeVolume(n);
  const double T = image->GetSpacing()[0];

  // Isosurface of the tetrahedral mesh. f = |x| is convex, so its linear
  // interpolant along an edge of length l lies above it by at most
  // l^2 / (8 r_min) (r_min >= R - l on an edge crossing the sphere): the
  // contour points satisfy R - T^2 / (8 (R - T)) <= |x| <= R (longest edge T).
  const double contourBound = T * T / (8.0 * (SphereRadius - T));
  double meshError = 0.0;
  {
    vtkNew<vtkBCCImageDataToUnstructuredGrid> convert;
    convert->SetInputData(image);
    vtkNew<vtkContourFilter> contour;
    contour->SetInputConnection(convert->GetOutputPort());
    contour->SetValue(0, SphereRadius);
    contour->Update();
    double lo, hi;
    RadiusRange(contour->GetOutput(), lo, hi);
    meshError = std::max(SphereRadius - lo, hi - SphereRadius);
  }
  CheckUnguardedContourIsCartesian(image, meshError);
  CheckRules();

  vtkBCCPipelineGuard::Install();
  BCC_CHECK(vtkBCCPipelineGuard::IsInstalled());
  vtkNew<vtkBCCImageDataToUnstructuredGrid> convert;
  convert->SetInputData(image);
  convert->Update();
  vtkUnstructuredGrid* mesh = convert->GetOutput();

  // Contour: refused on the volume, correct on the tetrahedral mesh.
  {
    vtkNew<vtkContourFilter> contour;
    BCC_CHECK(contour->GetExecutive()->IsA("vtkBCCPipelineGuard"));
    contour->SetInputData(image);
    contour->SetValue(0, SphereRadius);
    ExpectRefused(contour, "vtkContourFilter on BCC");

    vtkNew<vtkContourFilter> meshContour;
    meshContour->SetInputData(mesh);
    meshContour->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    meshContour->SetValue(0, SphereRadius);
    meshContour->Update();
    double lo, hi;
    RadiusRange(meshContour->GetOutput(), lo, hi);
    std::printf("mesh contour: %lld points, |x| in [%.6f, %.6f], R = %g, bound %.6f\n",
      static_cast<long long>(meshContour->GetOutput()->GetNumberOfPoints()), lo, hi,
      SphereRadius, contourBound);
    BCC_CHECK(meshContour->GetOutput()->GetNumberOfPoints() > 100);
    BCC_CHECK(lo >= SphereRadius - contourBound && hi <= SphereRadius + 1e-12);

    // A plain (Cartesian) image is not affected by the guard.
    vtkNew<vtkImageData> cartesian;
    cartesian->SetDimensions(5, 5, 5);
    cartesian->AllocateScalars(VTK_FLOAT, 1);
    for (vtkIdType id = 0; id < 125; ++id)
    {
      cartesian->GetPointData()->GetScalars()->SetTuple1(id, static_cast<double>(id % 5));
    }
    vtkNew<vtkContourFilter> plain;
    ErrorRecorder errors;
    errors.Watch(plain);
    plain->SetInputData(cartesian);
    plain->SetValue(0, 2.5);
    plain->Update();
    BCC_CHECK(errors.Errors == 0 && plain->GetOutput()->GetNumberOfPoints() == 25);

    // A BCC leaf of a composite input is refused too.
    vtkNew<vtkMultiBlockDataSet> blocks;
    blocks->SetNumberOfBlocks(1);
    blocks->SetBlock(0, image);
    vtkNew<vtkContourFilter> compositeContour;
    ErrorRecorder compositeErrors;
    compositeErrors.Watch(compositeContour);
    compositeContour->SetInputData(blocks);
    compositeContour->SetValue(0, SphereRadius);
    compositeContour->Update();
    BCC_CHECK(compositeErrors.SawGuard());
  }

  // Cut: refused on the volume; on the mesh a sphere cut (implicit function
  // |x|^2 - R^2, whose linear interpolant on an edge of length l is too high
  // by at most l^2/4) gives sqrt(R^2 - T^2/4) <= |x| <= R.
  {
    vtkNew<vtkSphere> sphere;
    sphere->SetRadius(SphereRadius);
    vtkNew<vtkCutter> cutter;
    cutter->SetCutFunction(sphere);
    cutter->SetInputData(image);
    ExpectRefused(cutter, "vtkCutter on BCC");

    vtkNew<vtkCutter> meshCutter;
    meshCutter->SetCutFunction(sphere);
    meshCutter->SetInputData(mesh);
    meshCutter->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    meshCutter->Update();
    double lo, hi;
    RadiusRange(meshCutter->GetOutput(), lo, hi);
    BCC_CHECK(meshCutter->GetOutput()->GetNumberOfPoints() > 100);
    BCC_CHECK(lo >= std::sqrt(SphereRadius * SphereRadius - T * T / 4.0) - 1e-12);
    BCC_CHECK(hi <= SphereRadius + 1e-12);

    // A plane slice of the mesh reproduces the linear field exactly.
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(0.1, 0.0, 0.137);
    plane->SetNormal(0.3, -0.2, 1.0);
    vtkNew<vtkCutter> slice;
    slice->SetCutFunction(plane);
    slice->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    slice->SetInputData(mesh);
    slice->Update();
    vtkPolyData* cut = slice->GetOutput();
    vtkDataArray* values = cut->GetPointData()->GetArray("linear");
    BCC_CHECK(cut->GetNumberOfPoints() > 100 && values);
    double worst = 0.0;
    for (vtkIdType id = 0; values && id < cut->GetNumberOfPoints(); ++id)
    {
      double x[3];
      cut->GetPoint(id, x);
      worst = std::max(worst, std::abs(plane->EvaluateFunction(x)));
      worst = std::max(worst, std::abs(values->GetTuple1(id) - Linear(x)));
    }
    std::printf("plane slice of the mesh: %lld points, max error %.3g\n",
      static_cast<long long>(cut->GetNumberOfPoints()), worst);
    // Exact up to rounding (intersections on short or nearly parallel edges).
    BCC_CHECK(worst < 1e-7);
  }

  // Threshold: a subset of the tetrahedra, on the BCC positions.
  {
    vtkNew<vtkThreshold> threshold;
    ErrorRecorder errors;
    errors.Watch(threshold);
    threshold->SetInputData(image);
    threshold->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    threshold->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "radius");
    threshold->SetLowerThreshold(0.0);
    threshold->SetUpperThreshold(SphereRadius);
    threshold->Update();
    vtkUnstructuredGrid* kept = threshold->GetOutput();
    // Expected: tetrahedra with all four vertices inside the sphere.
    vtkIdType expected = 0;
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < image->GetNumberOfCells(); ++c)
    {
      image->GetCellPoints(c, ids);
      bool inside = true;
      for (int v = 0; v < 4; ++v)
      {
        inside = inside && image->GetPointData()->GetScalars()->GetTuple1(ids->GetId(v)) <=
            SphereRadius;
      }
      expected += inside;
    }
    int notTetra = 0;
    for (vtkIdType c = 0; c < kept->GetNumberOfCells(); ++c)
    {
      notTetra += kept->GetCellType(c) != VTK_TETRA;
    }
    std::printf("threshold: %lld of %lld tetrahedra\n",
      static_cast<long long>(kept->GetNumberOfCells()),
      static_cast<long long>(image->GetNumberOfCells()));
    BCC_CHECK(errors.Errors == 0);
    BCC_CHECK(expected > 0 && kept->GetNumberOfCells() == expected);
    BCC_CHECK(notTetra == 0);
    BCC_CHECK(MaxDistanceToSamples(kept, image) < 1e-12);
  }

  // Probe: a BCC source reproduces a linear field exactly; a BCC input is
  // refused.
  {
    vtkNew<vtkPoints> where;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.9, 0.9);
    for (int i = 0; i < 2000; ++i)
    {
      where->InsertNextPoint(u(rng), u(rng), u(rng));
    }
    vtkNew<vtkPolyData> probePoints;
    probePoints->SetPoints(where);
    vtkNew<vtkProbeFilter> probe;
    probe->SetInputData(probePoints);
    probe->SetSourceData(image);
    probe->Update();
    auto* probed = vtkDataSet::SafeDownCast(probe->GetOutputDataObject(0));
    vtkDataArray* values = probed->GetPointData()->GetArray("linear");
    vtkDataArray* mask = probed->GetPointData()->GetArray(probe->GetValidPointMaskArrayName());
    BCC_CHECK(values && mask);
    double worst = 0.0;
    int valid = 0;
    for (vtkIdType id = 0; values && mask && id < probed->GetNumberOfPoints(); ++id)
    {
      double x[3];
      probed->GetPoint(id, x);
      valid += mask->GetTuple1(id) != 0.0;
      worst = std::max(worst, std::abs(values->GetTuple1(id) - Linear(x)));
    }
    std::printf("probe from a BCC source: %d valid, max error %.3g\n", valid, worst);
    BCC_CHECK(valid == 2000);
    BCC_CHECK(worst < 1e-9);

    vtkNew<vtkProbeFilter> wrongWay;
    wrongWay->SetInputData(image);
    wrongWay->SetSourceData(mesh);
    ExpectRefused(wrongWay, "vtkProbeFilter with BCC input");
  }

  // Outline: the BCC sample bounds.
  {
    vtkNew<vtkOutlineFilter> outline;
    outline->SetInputData(image);
    outline->Update();
    double ob[6], ib[6];
    outline->GetOutput()->GetBounds(ob);
    image->GetBounds(ib);
    for (int a = 0; a < 6; ++a)
    {
      BCC_CHECK(std::abs(ob[a] - ib[a]) < 1e-12);
    }
    // The secondary planes reach half a sample further in x and y.
    BCC_CHECK(std::abs(ib[1] - (-1.0 + (n - 0.5) * T)) < 1e-12);
  }

  // XML round trip: the reader makes a plain vtkImageData carrying the
  // description, which the guard hands on as a vtkBCCImageData.
  {
    const std::string file = bcctest::TempDir(argc, argv) + "/TestBCCStockFilters.vti";
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName(file.c_str());
    BCC_CHECK(writer->Write() == 1);
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkImageData* read = reader->GetOutput();
    BCC_CHECK(vtkBCCImageData::SafeDownCast(read));
    BCC_CHECK(vtkBCCImageData::HasLatticeDescription(read));
    auto view = vtkBCCImageData::GetBCCView(read);
    BCC_CHECK(view && view->GetNumberOfPoints() == image->GetNumberOfPoints());
    double worstPoint = 0.0, worstValue = 0.0;
    for (vtkIdType id = 0; view && id < view->GetNumberOfPoints(); ++id)
    {
      double a[3], b[3];
      view->GetPoint(id, a);
      image->GetPoint(id, b);
      worstPoint = std::max(worstPoint, std::sqrt(vtkMath::Distance2BetweenPoints(a, b)));
      worstValue = std::max(worstValue,
        std::abs(view->GetPointData()->GetArray("radius")->GetTuple1(id) -
          image->GetPointData()->GetArray("radius")->GetTuple1(id)));
    }
    BCC_CHECK(worstPoint == 0.0 && worstValue == 0.0);
  }

  // vtkImageData::ShallowCopy keeps the description.
  {
    vtkNew<vtkImageData> plain;
    plain->ShallowCopy(image);
    BCC_CHECK(vtkBCCImageData::HasLatticeDescription(plain));
    auto view = vtkBCCImageData::GetBCCView(plain);
    double a[3], b[3];
    view->GetPoint(n * n + 3, a); // on the first odd plane
    image->GetPoint(n * n + 3, b);
    BCC_CHECK(vtkMath::Distance2BetweenPoints(a, b) == 0.0);
  }

  // Surface filters: refused on the volume; on the mesh their points are
  // samples.
  {
    vtkNew<vtkDataSetSurfaceFilter> surface;
    surface->SetInputData(image);
    ExpectRefused(surface, "vtkDataSetSurfaceFilter on BCC");
    vtkNew<vtkGeometryFilter> geometry;
    geometry->SetInputData(image);
    ExpectRefused(geometry, "vtkGeometryFilter on BCC");

    vtkNew<vtkGeometryFilter> meshGeometry;
    meshGeometry->SetInputData(mesh);
    meshGeometry->Update();
    BCC_CHECK(meshGeometry->GetOutput()->GetNumberOfCells() > 0);
    BCC_CHECK(MaxDistanceToSamples(meshGeometry->GetOutput(), image) < 1e-12);
  }

  // Point data to cell data: one value per tetrahedron, the vertex mean
  // (for a linear field: its value at the centroid).
  {
    vtkNew<vtkPointDataToCellData> p2c;
    p2c->SetInputData(image);
    p2c->Update();
    auto* out = vtkDataSet::SafeDownCast(p2c->GetOutputDataObject(0));
    vtkDataArray* cellValues = out->GetCellData()->GetArray("linear");
    BCC_CHECK(cellValues && cellValues->GetNumberOfTuples() == image->GetNumberOfCells());
    BCC_CHECK(vtkBCCImageData::HasLatticeDescription(out));
    double worst = 0.0;
    for (vtkIdType c = 0; cellValues && c < image->GetNumberOfCells(); c += 97)
    {
      double centroid[3] = { 0, 0, 0 };
      vtkNew<vtkIdList> ids;
      image->GetCellPoints(c, ids);
      for (int v = 0; v < 4; ++v)
      {
        double x[3];
        image->GetPoint(ids->GetId(v), x);
        for (int a = 0; a < 3; ++a)
        {
          centroid[a] += 0.25 * x[a];
        }
      }
      worst = std::max(worst, std::abs(cellValues->GetTuple1(c) - Linear(centroid)));
    }
    BCC_CHECK(worst < 1e-12);
  }

  // An image filter: refused.
  {
    vtkNew<vtkImageGaussianSmooth> smooth;
    smooth->SetInputData(image);
    ExpectRefused(smooth, "vtkImageGaussianSmooth on BCC");
  }

  vtkBCCPipelineGuard::Uninstall();
  BCC_CHECK(!vtkBCCPipelineGuard::IsInstalled());
  vtkNew<vtkContourFilter> after;
  BCC_CHECK(!after->GetExecutive()->IsA("vtkBCCPipelineGuard"));
  BCC_CHECK(after->GetExecutive()->IsA("vtkCompositeDataPipeline"));
  return bcctest::Finish("TestBCCStockFilters");
}
