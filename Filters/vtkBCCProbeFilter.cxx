#include "vtkBCCProbeFilter.h"

#include "vtkBCCFilterUtilities.h"

#include "bccLattice.h"
#include "vtkBCCImageData.h"
#include "vtkBCCInterpolator.h"
#include "vtkBCCInterpolatorFactory.h"
#include "vtkCharArray.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkCellData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkBCCProbeFilter);

//------------------------------------------------------------------------------
vtkBCCProbeFilter::vtkBCCProbeFilter()
  : Scheme(vtkBCCInterpolatorFactory::BARYCENTRIC)
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
vtkBCCProbeFilter::~vtkBCCProbeFilter() = default;

//------------------------------------------------------------------------------
void vtkBCCProbeFilter::SetSourceConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

//------------------------------------------------------------------------------
void vtkBCCProbeFilter::SetSourceData(vtkDataObject* source)
{
  this->SetInputData(1, source);
}

//------------------------------------------------------------------------------
vtkDataObject* vtkBCCProbeFilter::GetSource()
{
  return this->GetNumberOfInputConnections(1) < 1 ? nullptr : this->GetExecutive()->GetInputData(1, 0);
}

//------------------------------------------------------------------------------
void vtkBCCProbeFilter::SetInterpolator(vtkBCCInterpolator* interpolator)
{
  if (this->Interpolator != interpolator)
  {
    this->Interpolator = interpolator;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkBCCInterpolator* vtkBCCProbeFilter::GetInterpolator()
{
  return this->Interpolator;
}

//------------------------------------------------------------------------------
vtkMTimeType vtkBCCProbeFilter::GetMTime()
{
  vtkMTimeType time = this->Superclass::GetMTime();
  if (this->Interpolator)
  {
    time = std::max(time, this->Interpolator->GetMTime());
  }
  return time;
}

//------------------------------------------------------------------------------
int vtkBCCProbeFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkDataSet" : "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkBCCProbeFilter::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The output has the structure of input 0, not of the source.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    outInfo->CopyEntry(inInfo, vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  }
  else
  {
    outInfo->Remove(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  }
  outInfo->Remove(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT());
  return 1;
}

//------------------------------------------------------------------------------
int vtkBCCProbeFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  for (auto* key : { vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(),
         vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(),
         vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS() })
  {
    if (outInfo->Has(key))
    {
      inInfo->CopyEntry(outInfo, key);
    }
  }
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    inInfo->CopyEntry(outInfo, vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT());
  }
  // The whole volume: every scheme may need any sample.
  if (vtkInformation* sourceInfo = inputVector[1]->GetInformationObject(0))
  {
    if (sourceInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      int wholeExtent[6];
      sourceInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), wholeExtent);
      bcc::RequestInputExtent(sourceInfo, wholeExtent);
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkBCCProbeFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0]);
  vtkImageData* source = vtkImageData::GetData(inputVector[1]);
  vtkDataSet* output = vtkDataSet::GetData(outputVector);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output dataset.");
    return 0;
  }
  if (!source)
  {
    vtkErrorMacro("No source volume (vtkImageData) on port 1.");
    return 0;
  }

  vtkBCCInterpolator* interpolator = this->Interpolator;
  if (!interpolator)
  {
    if (!this->SchemeInterpolator || this->SchemeInterpolatorScheme != this->Scheme)
    {
      this->SchemeInterpolator =
        vtkSmartPointer<vtkBCCInterpolator>::Take(vtkBCCInterpolatorFactory::New(this->Scheme));
      this->SchemeInterpolatorScheme = this->Scheme;
    }
    interpolator = this->SchemeInterpolator;
    if (!interpolator)
    {
      vtkErrorMacro("Cannot create an interpolator for scheme " << this->Scheme << ".");
      return 0;
    }
    interpolator->SetViewDirection(this->ViewDirection);
    interpolator->SetOutOfDomainPolicy(this->OutOfDomainPolicy);
    interpolator->SetOutOfDomainValue(this->OutOfDomainValue);
    interpolator->SetComponent(this->Component);
  }
  const bool sourceIsBCC = vtkBCCImageData::HasLatticeDescription(source);
  if (sourceIsBCC != interpolator->GetRequiresBCC())
  {
    vtkErrorMacro("The scheme '" << interpolator->GetSchemeName() << "' reconstructs "
                                 << (interpolator->GetRequiresBCC() ? "BCC" : "Cartesian")
                                 << " volumes but the source is "
                                 << (sourceIsBCC ? "BCC" : "Cartesian")
                                 << "; choose a scheme for its lattice.");
    return 0;
  }
  // Initialize() can copy or prefilter the whole volume: skip it when this
  // interpolator was already initialized with this source as it is.
  bool initialized = interpolator->IsInitialized() &&
    this->InitializedInterpolator == interpolator && this->InitializedSource == source &&
    source->GetMTime() < this->InitializeTime.GetMTime() &&
    interpolator->GetMTime() < this->InitializeTime.GetMTime();
  if (!initialized)
  {
    // The set-up (a prefilter can take long) is the first half of the progress.
    const bcc::ProgressForwarder forward(this, interpolator, 0.0, 0.5);
    initialized = interpolator->Initialize(source);
    if (initialized)
    {
      this->InitializedInterpolator = interpolator;
      this->InitializedSource = source;
      this->InitializeTime.Modified();
    }
  }
  if (!initialized)
  {
    vtkErrorMacro("The scheme '" << interpolator->GetSchemeName()
                                 << "' cannot reconstruct the source (see the previous error).");
    return 0;
  }

  double bounds[6];
  if (sourceIsBCC)
  {
    vtkSmartPointer<vtkBCCImageData> view = vtkBCCImageData::GetBCCView(source);
    bcc::Geometry geometry;
    bcc::Extent box;
    view->GetLatticeGeometry(geometry);
    view->GetLatticeExtent(box);
    box.Bounds(geometry, bounds);
  }
  else
  {
    source->GetBounds(bounds);
  }

  output->CopyStructure(input);
  output->GetPointData()->PassData(input->GetPointData());
  output->GetCellData()->PassData(input->GetCellData());
  output->GetFieldData()->PassData(input->GetFieldData());

  const vtkIdType n = input->GetNumberOfPoints();
  std::vector<double> xyz(static_cast<size_t>(3 * n));
  for (vtkIdType id = 0; id < n; ++id)
  {
    input->GetPoint(id, xyz.data() + 3 * id);
  }
  vtkDataArray* sourceScalars = source->GetPointData()->GetScalars();
  auto values = vtkSmartPointer<vtkDoubleArray>::New();
  values->SetName(sourceScalars && sourceScalars->GetName() ? sourceScalars->GetName() : "Scalars");
  values->SetNumberOfTuples(n);
  vtkSmartPointer<vtkDoubleArray> gradients;
  if (this->ComputeGradients)
  {
    gradients = vtkSmartPointer<vtkDoubleArray>::New();
    gradients->SetName("Gradient");
    gradients->SetNumberOfComponents(3);
    gradients->SetNumberOfTuples(n);
  }
  auto mask = vtkSmartPointer<vtkCharArray>::New();
  mask->SetName("vtkValidPointMask");
  mask->SetNumberOfTuples(n);

  // Ten blocks, each evaluated in parallel, with progress in between.
  const vtkIdType block = std::max<vtkIdType>(1024, (n + 9) / 10);
  for (vtkIdType begin = 0; begin < n; begin += block)
  {
    if (this->GetAbortExecute())
    {
      output->Initialize();
      return 1;
    }
    const vtkIdType count = std::min(block, n - begin);
    interpolator->EvaluateBatch(count, xyz.data() + 3 * begin, values->GetPointer(begin),
      gradients ? gradients->GetPointer(3 * begin) : nullptr);
    for (vtkIdType id = begin; id < begin + count; ++id)
    {
      const double* x = xyz.data() + 3 * id;
      const bool inside = x[0] >= bounds[0] && x[0] <= bounds[1] && x[1] >= bounds[2] &&
        x[1] <= bounds[3] && x[2] >= bounds[4] && x[2] <= bounds[5];
      mask->SetValue(id, inside ? 1 : 0);
    }
    this->UpdateProgress(0.5 + 0.5 * static_cast<double>(begin + count) / static_cast<double>(n));
  }
  output->GetPointData()->AddArray(mask);
  if (gradients)
  {
    output->GetPointData()->AddArray(gradients);
  }
  output->GetPointData()->SetScalars(values);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBCCProbeFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* name = vtkBCCInterpolatorFactory::GetSchemeName(this->Scheme);
  os << indent << "Scheme: " << this->Scheme << " (" << (name ? name : "unknown") << ")\n";
  os << indent << "Interpolator: " << (this->Interpolator ? this->Interpolator->GetSchemeName() : "(none)")
     << "\n";
  os << indent << "ViewDirection: (" << this->ViewDirection[0] << ", " << this->ViewDirection[1]
     << ", " << this->ViewDirection[2] << ")\n";
  os << indent << "OutOfDomainPolicy: " << this->OutOfDomainPolicy << "\n";
  os << indent << "OutOfDomainValue: " << this->OutOfDomainValue << "\n";
  os << indent << "Component: " << this->Component << "\n";
  os << indent << "ComputeGradients: " << (this->ComputeGradients ? "on" : "off") << "\n";
}
