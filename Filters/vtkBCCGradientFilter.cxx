#include "vtkBCCGradientFilter.h"

#include "bccGradientEstimators.h"
#include "bccSampleGrid.h"
#include "vtkBCCFilterUtilities.h"
#include "vtkBCCImageData.h"
#include "vtkBCCInterpolator.h"
#include "vtkBCCInterpolatorFactory.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkExtentTranslator.h"
#include "vtkInformationIntegerRequestKey.h"
#include "vtkNew.h"
#include "vtkCellData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkBCCSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkBCCGradientFilter);

//------------------------------------------------------------------------------
vtkBCCGradientFilter::vtkBCCGradientFilter()
  : Scheme(vtkBCCInterpolatorFactory::BARYCENTRIC)
{
}

//------------------------------------------------------------------------------
vtkBCCGradientFilter::~vtkBCCGradientFilter() = default;

//------------------------------------------------------------------------------
const char* vtkBCCGradientFilter::GetMethodAsString()
{
  switch (this->Method)
  {
    case CENTRAL_DIFFERENCES_1:
      return "CentralDifferences1";
    case CENTRAL_DIFFERENCES_2:
      return "CentralDifferences2";
    case CENTRAL_DIFFERENCES_3:
      return "CentralDifferences3";
    case SOBEL:
      return "Sobel";
    case ADAPTIVE_GREY_LEVEL:
      return "AdaptiveGreyLevel";
    default:
      return "Reconstruction";
  }
}

//------------------------------------------------------------------------------
bool vtkBCCGradientFilter::EstimateByReconstruction(vtkBCCImageData* input, double* gradients)
{
  if (!vtkBCCInterpolatorFactory::IsBCCScheme(this->Scheme))
  {
    const char* name = vtkBCCInterpolatorFactory::GetSchemeName(this->Scheme);
    vtkErrorMacro("Scheme " << this->Scheme << " (" << (name ? name : "unknown")
                            << ") is not a BCC reconstruction scheme.");
    return false;
  }
  auto interpolator =
    vtkSmartPointer<vtkBCCInterpolator>::Take(vtkBCCInterpolatorFactory::New(this->Scheme));
  if (!interpolator)
  {
    vtkErrorMacro("Cannot create the reconstruction scheme " << this->Scheme << ".");
    return false;
  }
  interpolator->SetComponent(this->Component);
  interpolator->SetOutOfDomainPolicyToClamp();
  bool initialized;
  {
    // The set-up (a prefilter can take long) is the first half of the progress.
    const bcc::ProgressForwarder forward(this, interpolator, 0.0, 0.5);
    initialized = interpolator->Initialize(input);
  }
  if (!initialized)
  {
    vtkErrorMacro("The scheme '" << interpolator->GetSchemeName()
                                 << "' cannot reconstruct the input (see the previous error).");
    return false;
  }
  bcc::Geometry geometry;
  bcc::Extent box;
  input->GetLatticeGeometry(geometry);
  input->GetLatticeExtent(box);
  const vtkIdType n = box.NumberOfSamples();
  // Ten blocks of positions, each evaluated in parallel, with progress between.
  const vtkIdType block = std::max<vtkIdType>(1024, (n + 9) / 10);
  std::vector<double> xyz, values;
  for (vtkIdType begin = 0; begin < n; begin += block)
  {
    if (this->GetAbortExecute())
    {
      return false;
    }
    const vtkIdType count = std::min(block, n - begin);
    xyz.resize(static_cast<size_t>(3 * count));
    values.resize(static_cast<size_t>(count));
    for (vtkIdType id = 0; id < count; ++id)
    {
      const auto ijk = box.PointIndex(begin + id);
      geometry.IndexToPosition(ijk[0], ijk[1], ijk[2], xyz.data() + 3 * id);
    }
    interpolator->EvaluateBatch(count, xyz.data(), values.data(), gradients + 3 * begin);
    this->UpdateProgress(0.5 + 0.5 * static_cast<double>(begin + count) / static_cast<double>(n));
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkBCCGradientFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!output)
  {
    vtkErrorMacro("No output image data.");
    return 0;
  }
  output->Initialize();
  vtkSmartPointer<vtkBCCImageData> input = this->GetBCCInput(inputVector);
  if (!input)
  {
    return 0;
  }
  vtkDataArray* scalars = input->GetPointData()->GetScalars();
  if (!scalars)
  {
    vtkErrorMacro("The input has no active point scalars.");
    return 0;
  }
  if (this->Component >= scalars->GetNumberOfComponents())
  {
    vtkErrorMacro("Component " << this->Component << " does not exist: the scalars have "
                               << scalars->GetNumberOfComponents() << ".");
    return 0;
  }
  bcc::Geometry geometry;
  bcc::Extent box;
  input->GetLatticeGeometry(geometry);
  input->GetLatticeExtent(box);
  const vtkIdType n = box.NumberOfSamples();
  if (scalars->GetNumberOfTuples() != n)
  {
    vtkErrorMacro("The input scalars have " << scalars->GetNumberOfTuples()
                                            << " tuples for an extent of " << n << " samples.");
    return 0;
  }

  // Up front: the double gradient and magnitude (32 B/sample) and the
  // samples as doubles (finite differences) or the scheme's set-up
  // (reconstruction: vtkBCCInterpolator::EstimateInitializeBytes) and its
  // blocks of positions and values (EstimateByReconstruction). Measured at
  // 128^3 (1.46 M samples): 40.0 B/sample (central differences) and 35.3
  // (barycentric reconstruction), as counted here.
  double bytes = 4.0 * sizeof(double) * n;
  if (this->Method == RECONSTRUCTION && vtkBCCInterpolatorFactory::IsBCCScheme(this->Scheme))
  {
    bytes += 4.0 * sizeof(double) * std::max<vtkIdType>(1024, (n + 9) / 10);
    auto scheme =
      vtkSmartPointer<vtkBCCInterpolator>::Take(vtkBCCInterpolatorFactory::New(this->Scheme));
    if (scheme)
    {
      scheme->SetComponent(this->Component);
      bytes += scheme->EstimateInitializeBytes(input);
    }
  }
  else
  {
    bytes += sizeof(double) * n;
  }
  if (!bcc::CheckMemoryBudget(this, bytes, "The gradient (output and work space)",
        "compute it on a sub-volume (vtkBCCExtractVOI) or let the mapper shade from its own "
        "on-the-fly gradients",
        static_cast<double>(n)))
  {
    return 0;
  }

  auto gradient = vtkSmartPointer<vtkDoubleArray>::New();
  gradient->SetName("Gradient");
  gradient->SetNumberOfComponents(3);
  auto magnitude = vtkSmartPointer<vtkDoubleArray>::New();
  magnitude->SetName("GradientMagnitude");
  if (!bcc::AllocateTuples(this, gradient, n) || !bcc::AllocateTuples(this, magnitude, n))
  {
    return 0;
  }
  double* g = gradient->GetPointer(0);

  bool completed = true;
  if (this->Method == RECONSTRUCTION)
  {
    completed = this->EstimateByReconstruction(input, g);
    if (!completed && !this->GetAbortExecute())
    {
      return 0;
    }
  }
  else
  {
    std::vector<double> samples(static_cast<size_t>(n));
    const int component = this->Component;
    vtkBCCSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType id = begin; id < end; ++id)
      {
        samples[static_cast<size_t>(id)] = scalars->GetComponent(id, component);
      }
    });
    bcc::SampleGrid grid;
    grid.Data = samples.data();
    grid.Box = box;
    grid.Lattice = geometry;
    grid.IsBCC = true;
    grid.Policy = bcc::OutOfDomain::Clamp;
    const int method = this->Method;
    completed = bcc::ParallelForWithProgress(this, 0, n, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType id = begin; id < end; ++id)
      {
        const auto ijk = box.PointIndex(id);
        const bcc::Lattice3 L = bcc::IndexToLattice(ijk[0], ijk[1], ijk[2]);
        double* out = g + 3 * id;
        switch (method)
        {
          case CENTRAL_DIFFERENCES_1:
            bcc::CentralDifferences1(grid, L, out);
            break;
          case CENTRAL_DIFFERENCES_2:
            bcc::CentralDifferences2(grid, L, out);
            break;
          case SOBEL:
            bcc::Sobel(grid, L, out);
            break;
          case ADAPTIVE_GREY_LEVEL:
            bcc::AdaptiveGreyLevel(grid, L, out);
            break;
          default:
            bcc::CentralDifferences3(grid, L, out);
            break;
        }
      }
    });
  }
  if (!completed)
  {
    return 1; // aborted: empty output
  }
  double* m = magnitude->GetPointer(0);
  vtkBCCSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType id = begin; id < end; ++id)
    {
      const double* v = g + 3 * id;
      m[id] = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    }
  });
  output->ShallowCopy(input);
  vtkBCCImageData::AddLatticeDescription(output);
  output->GetPointData()->AddArray(gradient);
  output->GetPointData()->AddArray(magnitude);
  // A piece: the input was grown by the stencil's reach; keep the request.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    int requested[6], extent[6];
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), requested);
    output->GetExtent(extent);
    if (!std::equal(requested, requested + 6, extent))
    {
      // Cell data are per tetrahedron, which vtkImageData::Crop would cut as
      // voxels; the pipeline marks the piece's ghost cells again.
      output->GetCellData()->Initialize();
      output->Crop(requested);
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkBCCGradientFilter::RequestInformation(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->Superclass::RequestInformation(request, inputVector, outputVector))
  {
    return 0;
  }
  outputVector->GetInformationObject(0)->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkBCCGradientFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int whole[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  if (this->Method == RECONSTRUCTION)
  {
    // A scheme may need any sample (the box splines' prefilters are global).
    bcc::RequestInputExtent(inInfo, whole);
    return 1;
  }
  int extent[6];
  std::copy(whole, whole + 6, extent);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  }
  // The executive turns a piece request into its extent only when this
  // filter executes; do the same translation here to ask for the piece.
  const int pieces = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
  if (pieces > 1)
  {
    const int piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
    const int ghosts = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS());
    int splitMode = vtkExtentTranslator::BLOCK_MODE;
    if (outInfo->Has(vtkExtentTranslator::UPDATE_SPLIT_MODE()))
    {
      splitMode = outInfo->Get(vtkExtentTranslator::UPDATE_SPLIT_MODE());
    }
    const int all[6] = { extent[0], extent[1], extent[2], extent[3], extent[4], extent[5] };
    vtkNew<vtkExtentTranslator> translator;
    translator->PieceToExtentThreadSafe(piece, pieces, ghosts, const_cast<int*>(all), extent, splitMode, 0);
  }
  // Every stencil reads at most one index along i and j and two planes along
  // k away from a sample (the own sub-lattice's neighbours).
  const int reach[3] = { 1, 1, 2 };
  for (int a = 0; a < 3; ++a)
  {
    extent[2 * a] = std::max(whole[2 * a], extent[2 * a] - reach[a]);
    extent[2 * a + 1] = std::min(whole[2 * a + 1], extent[2 * a + 1] + reach[a]);
  }
  bcc::RequestInputExtent(inInfo, extent);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBCCGradientFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* name = vtkBCCInterpolatorFactory::GetSchemeName(this->Scheme);
  os << indent << "Method: " << this->GetMethodAsString() << "\n";
  os << indent << "Scheme: " << this->Scheme << " (" << (name ? name : "unknown") << ")\n";
  os << indent << "Component: " << this->Component << "\n";
}
