#include "vtkBCCProbeLineFilter.h"

#include "vtkBCCInterpolatorFactory.h"
#include "vtkBCCProbeFilter.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <string>
#include <vector>

vtkStandardNewMacro(vtkBCCProbeLineFilter);

//------------------------------------------------------------------------------
vtkBCCProbeLineFilter::vtkBCCProbeLineFilter()
  : Scheme(vtkBCCInterpolatorFactory::BARYCENTRIC)
{
}

//------------------------------------------------------------------------------
vtkBCCProbeLineFilter::~vtkBCCProbeLineFilter() = default;

//------------------------------------------------------------------------------
int vtkBCCProbeLineFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkBCCProbeLineFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The line may cross any part of the volume (and a scheme's prefilter
  // needs all of it): ask for the whole extent.
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  int whole[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), whole, 6);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  return 1;
}

//------------------------------------------------------------------------------
int vtkBCCProbeLineFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* volume = vtkImageData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (!volume || !output)
  {
    vtkErrorMacro("Missing input volume or output.");
    return 0;
  }
  output->Initialize();

  // The line.
  const vtkIdType n = static_cast<vtkIdType>(this->Resolution) + 1;
  const double length = std::sqrt(vtkMath::Distance2BetweenPoints(this->Point1, this->Point2));
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> arcLength;
  arcLength->SetName("arc_length");
  arcLength->SetNumberOfTuples(n);
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<int>(n));
  for (vtkIdType id = 0; id < n; ++id)
  {
    const double t = static_cast<double>(id) / this->Resolution;
    double x[3];
    for (int a = 0; a < 3; ++a)
    {
      x[a] = this->Point1[a] + t * (this->Point2[a] - this->Point1[a]);
    }
    points->SetPoint(id, x);
    arcLength->SetValue(id, t * length);
    lines->InsertCellPoint(id);
  }
  vtkNew<vtkPolyData> line;
  line->SetPoints(points);
  line->SetLines(lines);

  // Every numeric point array, component by component, through a probe of
  // its own (kept between executions with its source, so that the volume is
  // copied into the reconstruction only when it changed).
  vtkPointData* volumeData = volume->GetPointData();
  vtkDataArray* activeScalars = volumeData->GetScalars();
  std::vector<vtkDataArray*> arrays;
  int total = 0;
  for (int a = 0; a < volumeData->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = volumeData->GetArray(a);
    if (array && array->GetName() && std::string(array->GetName()) != "vtkValidPointMask")
    {
      arrays.push_back(array);
      total += array->GetNumberOfComponents();
    }
  }
  if (arrays.empty())
  {
    vtkErrorMacro("The input volume has no named numeric point arrays to probe.");
    return 0;
  }
  if (this->Channels.size() != static_cast<size_t>(total) || this->ChannelVolume != volume ||
    volume->GetMTime() >= this->ChannelTime.GetMTime())
  {
    this->Channels.clear();
    for (vtkDataArray* array : arrays)
    {
      // A shallow copy whose active scalars are this array.
      vtkSmartPointer<vtkImageData> source =
        vtkSmartPointer<vtkImageData>::Take(volume->NewInstance());
      source->ShallowCopy(volume);
      source->GetPointData()->SetActiveScalars(array->GetName());
      for (int c = 0; c < array->GetNumberOfComponents(); ++c)
      {
        auto probe = vtkSmartPointer<vtkBCCProbeFilter>::New();
        probe->SetSourceData(source);
        probe->SetComponent(c);
        this->Channels.push_back(probe);
      }
    }
    this->ChannelVolume = volume;
    this->ChannelTime.Modified();
  }
  vtkSmartPointer<vtkDataArray> mask;
  std::vector<vtkSmartPointer<vtkDoubleArray>> results;
  size_t channel = 0;
  for (vtkDataArray* array : arrays)
  {
    const int components = array->GetNumberOfComponents();
    auto result = vtkSmartPointer<vtkDoubleArray>::New();
    result->SetName(array->GetName());
    result->SetNumberOfComponents(components);
    result->SetNumberOfTuples(n);
    for (int c = 0; c < components; ++c, ++channel)
    {
      if (this->GetAbortExecute())
      {
        output->Initialize();
        return 1;
      }
      vtkBCCProbeFilter* probe = this->Channels[channel];
      probe->SetInputData(line);
      probe->SetScheme(this->Scheme);
      probe->SetOutOfDomainPolicy(this->OutOfDomainPolicy);
      probe->SetOutOfDomainValue(this->OutOfDomainValue);
      probe->Update();
      vtkDataSet* probed = probe->GetOutput();
      vtkDataArray* values = probed ? probed->GetPointData()->GetArray(array->GetName()) : nullptr;
      if (!values || values->GetNumberOfTuples() != n)
      {
        vtkErrorMacro("Probing '" << array->GetName() << "' failed (see the previous error).");
        return 0;
      }
      result->CopyComponent(c, values, 0);
      if (!mask)
      {
        mask = probed->GetPointData()->GetArray("vtkValidPointMask");
      }
      probe->SetInputData(static_cast<vtkDataObject*>(nullptr)); // keep no reference to the line
      this->UpdateProgress(static_cast<double>(channel + 1) / total);
    }
    results.push_back(result);
  }

  output->SetPoints(points);
  output->SetLines(lines);
  vtkPointData* outPD = output->GetPointData();
  outPD->AddArray(arcLength);
  if (mask)
  {
    outPD->AddArray(mask);
  }
  for (size_t r = 0; r < results.size(); ++r)
  {
    outPD->AddArray(results[r]);
    if (arrays[r] == activeScalars)
    {
      outPD->SetActiveScalars(results[r]->GetName());
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkBCCProbeLineFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Point1: (" << this->Point1[0] << ", " << this->Point1[1] << ", "
     << this->Point1[2] << ")\n";
  os << indent << "Point2: (" << this->Point2[0] << ", " << this->Point2[1] << ", "
     << this->Point2[2] << ")\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "Scheme: " << this->Scheme << "\n";
  os << indent << "OutOfDomainPolicy: " << this->OutOfDomainPolicy << "\n";
  os << indent << "OutOfDomainValue: " << this->OutOfDomainValue << "\n";
}
