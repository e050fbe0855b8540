#include "vtkBCCOutlineRepresentation.h"

#include "vtkBCCImageData.h"
#include "bccLattice.h"

#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataObjectTree.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkOutlineSource.h"
#include "vtkPVGeometryFilter.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

namespace
{
/**
 * vtkPVGeometryFilter whose outline of a BCC volume is the box of the
 * lattice's bounds; any other input or mode goes to the superclass.
 */
class vtkBCCOutlineGeometryFilter : public vtkPVGeometryFilter
{
public:
  static vtkBCCOutlineGeometryFilter* New();
  vtkTypeMacro(vtkBCCOutlineGeometryFilter, vtkPVGeometryFilter);

protected:
  vtkBCCOutlineGeometryFilter() = default;
  ~vtkBCCOutlineGeometryFilter() override = default;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override
  {
    vtkImageData* image = vtkImageData::GetData(inputVector[0], 0);
    vtkSmartPointer<vtkBCCImageData> bcc =
      this->UseOutline && image ? vtkBCCImageData::GetBCCView(image) : nullptr;
    vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
    if (!bcc || !output)
    {
      return this->Superclass::RequestData(request, inputVector, outputVector);
    }
    output->GetFieldData()->PassData(image->GetFieldData());
    this->OutlineFlag = 1;

    // The whole volume's box (as the superclass: every piece knows it, piece 0
    // draws it).
    vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
    int extent[6];
    image->GetExtent(extent);
    if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      int whole[6];
      inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
      if (whole[0] <= whole[1] && whole[2] <= whole[3] && whole[4] <= whole[5])
      {
        std::copy(whole, whole + 6, extent);
      }
    }
    vtkInformation* outInfo = outputVector->GetInformationObject(0);
    const int piece = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
      ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
      : 0;
    const bcc::Extent box = bcc::Extent::FromInts(extent);
    if (piece != 0 || box.IsEmpty())
    {
      output->SetPoints(vtkSmartPointer<vtkPoints>::New());
      return 1;
    }
    this->LatticeOutline(bcc, box);
    output->SetPoints(this->OutlineSource->GetOutput()->GetPoints());
    output->SetLines(this->OutlineSource->GetOutput()->GetLines());
    return 1;
  }

  /**
   * Composite data: the superclass draws one outline per leaf, a BCC leaf's
   * from its Cartesian index box (its own extent: the leaf lies wholly in this
   * process). Each such box is moved onto the leaf's lattice bounds; the
   * topology, composite index and block colours the superclass made stay.
   */
  int RequestDataObjectTree(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override
  {
    if (!this->Superclass::RequestDataObjectTree(request, inputVector, outputVector))
    {
      return 0;
    }
    vtkDataObjectTree* input = vtkDataObjectTree::GetData(inputVector[0], 0);
    vtkDataObjectTree* output = vtkDataObjectTree::GetData(outputVector, 0);
    if (!this->UseOutline || !input || !output)
    {
      return 1;
    }
    vtkSmartPointer<vtkDataObjectTreeIterator> leaves;
    leaves.TakeReference(input->NewTreeIterator());
    leaves->VisitOnlyLeavesOn();
    leaves->SkipEmptyNodesOn();
    for (leaves->InitTraversal(); !leaves->IsDoneWithTraversal(); leaves->GoToNextItem())
    {
      vtkImageData* image = vtkImageData::SafeDownCast(leaves->GetCurrentDataObject());
      vtkSmartPointer<vtkBCCImageData> bcc = image ? vtkBCCImageData::GetBCCView(image) : nullptr;
      vtkPolyData* outline = vtkPolyData::SafeDownCast(output->GetDataSet(leaves));
      const bcc::Extent box = bcc ? bcc::Extent::FromInts(image->GetExtent()) : bcc::Extent();
      if (!bcc || !outline || box.IsEmpty() || outline->GetNumberOfPoints() != 8)
      {
        continue;
      }
      this->LatticeOutline(bcc, box);
      outline->GetPoints()->DeepCopy(this->OutlineSource->GetOutput()->GetPoints());
      outline->Modified();
    }
    return 1;
  }

  /** OutlineSource updated to the box of the lattice bounds of `box` of `bcc`. */
  void LatticeOutline(vtkBCCImageData* bcc, const bcc::Extent& box)
  {
    bcc::Geometry geometry;
    bcc->GetLatticeGeometry(geometry);
    double bounds[6];
    box.Bounds(geometry, bounds);
    this->OutlineSource->SetBounds(bounds);
    this->OutlineSource->Update();
  }

private:
  vtkBCCOutlineGeometryFilter(const vtkBCCOutlineGeometryFilter&) = delete;
  void operator=(const vtkBCCOutlineGeometryFilter&) = delete;
};
vtkStandardNewMacro(vtkBCCOutlineGeometryFilter);
}

vtkStandardNewMacro(vtkBCCOutlineRepresentation);

//------------------------------------------------------------------------------
vtkBCCOutlineRepresentation::vtkBCCOutlineRepresentation()
{
  // vtkGeometryRepresentation's documented way to replace its geometry filter:
  // swap the member, then SetupDefaults() again (it reconnects the pipeline and
  // resets the filter's options, after which the outline is switched back on).
  this->GeometryFilter->Delete();
  this->GeometryFilter = vtkBCCOutlineGeometryFilter::New();
  this->GeometryFilter->AddObserver(vtkCommand::ProgressEvent, this,
    &vtkBCCOutlineRepresentation::HandleGeometryRepresentationProgress);
  this->SetupDefaults();
  this->SetUseOutline(1);
}

//------------------------------------------------------------------------------
vtkBCCOutlineRepresentation::~vtkBCCOutlineRepresentation() = default;

//------------------------------------------------------------------------------
void vtkBCCOutlineRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
