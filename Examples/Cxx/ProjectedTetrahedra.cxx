// Rung 2b of the examples: direct volume rendering of a BCC volume from C++.
// Samples Marschner-Lobb on the BCC lattice equivalent to CC 64^3 (45x45x90),
// draws it with vtkBCCProjectedTetrahedraMapper (pre-integrated, shaded with
// Phong) in an offscreen window, writes <prefix>_pt.png and prints the
// mapper's statistics (thesis Table 7.4). Needs an X display (xvfb-run -a).
#include "vtkBCCAnalyticField.h"
#include "vtkBCCAnalyticSource.h"
#include "vtkBCCProjectedTetrahedraMapper.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>
#include <string>

int main(int argc, char* argv[])
{
  const std::string prefix = argc > 1 ? argv[1] : "ml_bcc";

  vtkNew<vtkBCCAnalyticSource> source;
  source->SetLatticeToBCC();
  source->GetField()->SetFieldTypeToMarschnerLobb();
  source->SetDimensions(45, 45, 90);

  // Transfer functions and lighting come from the vtkVolumeProperty, as for
  // VTK's own volume mappers.
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(0.0, 0.2, 0.3, 1.0);
  colour->AddRGBPoint(0.5, 0.95, 0.95, 0.9);
  colour->AddRGBPoint(1.0, 1.0, 0.55, 0.15);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.35, 0.0);
  opacity->AddPoint(0.5, 0.6);
  opacity->AddPoint(0.65, 0.0);
  opacity->AddPoint(1.0, 0.0);
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(colour);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.1);
  property->ShadeOn();

  vtkNew<vtkBCCProjectedTetrahedraMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  mapper->SetOpticalModelToPreIntegrated();
  mapper->SetShadingModel(vtkBCCProjectedTetrahedraMapper::PRE_INTEGRATION_PHONG);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(2.4, 2.0, 2.5);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(1.5);
  renderer->ResetCameraClippingRange();
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(400, 400);
  window->AddRenderer(renderer);
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName((prefix + "_pt.png").c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();

  std::printf("projected tetrahedra: %lld tetrahedra, %lld visible in %lld complexes, "
              "structure %lld bytes (thesis formula %lld), frame %.3f s -> %s_pt.png\n",
    static_cast<long long>(mapper->GetNumberOfTetrahedra()),
    static_cast<long long>(mapper->GetNumberOfVisibleTetrahedra()),
    static_cast<long long>(mapper->GetNumberOfVisibleComplexes()),
    static_cast<long long>(mapper->GetStructureMemorySize()),
    static_cast<long long>(mapper->GetThesisMemoryEstimate()), mapper->GetLastRenderTime(),
    prefix.c_str());
  return mapper->GetNumberOfVisibleTetrahedra() > 0 ? 0 : 1;
}
