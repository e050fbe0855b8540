// vtkBCCTextureSlicingMapper from C++: VTK regression images (vtkTesting
// against Testing/Data/Baseline) of 3D mode, 2D mode and 2D mode with
// multi-texture blending on a BCC and a Cartesian Marschner-Lobb volume, the
// lazily built stacks, a one-plane volume (nothing drawn) and a refusal.
#include "BCCTestUtilities.h"

#include "vtkAutoInit.h"
#include "vtkBCCAnalyticField.h"
#include "vtkBCCAnalyticSource.h"
#include "vtkBCCTextureSlicingMapper.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTesting.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cstdio>
#include <string>

VTK_MODULE_INIT(vtkRenderingOpenGL2);

namespace
{
vtkSmartPointer<vtkVolumeProperty> MakeProperty()
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(0.0, 0.2, 0.3, 1.0);
  colour->AddRGBPoint(0.5, 0.9, 0.9, 0.9);
  colour->AddRGBPoint(1.0, 1.0, 0.6, 0.2);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  opacity->AddPoint(0.35, 0.0);
  opacity->AddPoint(0.5, 0.5);
  opacity->AddPoint(0.65, 0.0);
  opacity->AddPoint(1.0, 0.0);
  property->SetColor(colour);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.1);
  property->SetInterpolationTypeToLinear();
  return property;
}

vtkSmartPointer<vtkImageData> MarschnerLobb(bool bcc, int nz = 0)
{
  vtkNew<vtkBCCAnalyticSource> source;
  source->SetFieldType(vtkBCCAnalyticField::MARSCHNER_LOBB);
  if (bcc)
  {
    source->SetLatticeToBCC();
    source->SetDimensions(45, 45, nz > 0 ? nz : 90);
  }
  else
  {
    source->SetLatticeToCartesian();
    source->SetDimensions(64, 64, 64);
  }
  source->Update();
  vtkSmartPointer<vtkImageData> out = source->GetOutput();
  return out;
}

struct ErrorCounter : public vtkCommand
{
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  int Count = 0;
};

struct Scene
{
  vtkNew<vtkBCCTextureSlicingMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<ErrorCounter> Errors;
  Scene(vtkImageData* input, vtkVolumeProperty* property)
  {
    this->Mapper->SetInputData(input);
    this->Mapper->AddObserver(vtkCommand::ErrorEvent, this->Errors);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(property);
    this->Renderer->AddVolume(this->Volume);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetPosition(2.4, 2.0, 2.5);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetParallelProjection(1);
    camera->SetParallelScale(1.5);
    camera->SetClippingRange(0.5, 10.0);
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(160, 160);
    this->Window->AddRenderer(this->Renderer);
  }
};
}

int main(int argc, char* argv[])
{
  const std::string data = bcctest::DataDir(argc, argv);
  const std::string temp = bcctest::TempDir(argc, argv);
  vtkNew<vtkRenderWindow> keeper; // keeps the X server from resetting between windows
  keeper->SetOffScreenRendering(1);
  keeper->SetSize(8, 8);
  keeper->Render();
  const char* modes[3] = { "3D", "2D", "2DBlend" };
  for (int lattice = 0; lattice < 2; ++lattice)
  {
    const bool bcc = lattice == 0;
    vtkSmartPointer<vtkImageData> volume = MarschnerLobb(bcc);
    vtkSmartPointer<vtkVolumeProperty> property = MakeProperty();
    for (int mode = 0; mode < 3; ++mode)
    {
      Scene scene(volume, property);
      scene.Mapper->SetMode(mode == 0 ? vtkBCCTextureSlicingMapper::MODE_3D
                                      : vtkBCCTextureSlicingMapper::MODE_2D);
      if (mode == 2)
      {
        scene.Mapper->MultiTextureBlendingOn();
        scene.Mapper->SetSliceSpacing(0.25 * volume->GetSpacing()[2]);
      }
      scene.Window->Render();
      const std::string name =
        std::string("TestBCCTextureSlicingMapper_") + (bcc ? "BCC_" : "CC_") + modes[mode];
      vtkNew<vtkTesting> testing;
      testing->AddArgument("-V");
      testing->AddArgument((data + "/Baseline/" + name + ".png").c_str());
      testing->AddArgument("-T");
      testing->AddArgument(temp.c_str());
      testing->SetRenderWindow(scene.Window);
      const int result = testing->RegressionTest(15.0);
      std::printf("%s: regression %s, %d slices, %.0f texture bytes\n", name.c_str(),
        result == vtkTesting::PASSED ? "passed" : "FAILED", scene.Mapper->GetLastSliceCount(),
        scene.Mapper->GetResidentTextureMemory());
      BCC_CHECK(result == vtkTesting::PASSED);
      BCC_CHECK(scene.Errors->Count == 0);
      if (mode != 0)
      {
        // Only the stack the view needs is resident (the view's largest component is z).
        const int axis = scene.Mapper->GetLastStackAxis();
        BCC_CHECK(axis == 2);
        BCC_CHECK(scene.Mapper->GetStackResident(2) && !scene.Mapper->GetStackResident(0) &&
          !scene.Mapper->GetStackResident(1));
      }
    }
  }

  // One BCC plane encloses no volume: nothing drawn, no error.
  {
    Scene scene(MarschnerLobb(true, 1), MakeProperty());
    scene.Window->Render();
    BCC_CHECK(scene.Errors->Count == 0);
    BCC_CHECK(scene.Mapper->GetLastSliceCount() == 0);
  }
  // A refusal is an error, not a wrong image.
  {
    Scene scene(MarschnerLobb(true), MakeProperty());
    scene.Mapper->SetBlendModeToAverageIntensity();
    scene.Window->Render();
    BCC_CHECK(scene.Errors->Count == 1);
  }
  return bcctest::Finish("TestBCCTextureSlicingMapper");
}
