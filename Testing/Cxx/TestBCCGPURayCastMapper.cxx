// vtkBCCGPURayCastMapper from C++: VTK regression images (vtkTesting against
// Testing/Data/Baseline) of a BCC Marschner-Lobb volume with the default
// (barycentric) and the quintic box spline scheme, composite and MIP; the
// BCC bounds; the error for a scheme without a GPU form.
#include "BCCTestUtilities.h"

#include "vtkAutoInit.h"
#include "vtkBCCAnalyticField.h"
#include "vtkBCCAnalyticSource.h"
#include "vtkBCCGPURayCastMapper.h"
#include "vtkBCCImageData.h"
#include "vtkBCCInterpolatorFactory.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTesting.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <cstdio>
#include <string>

VTK_MODULE_INIT(vtkRenderingOpenGL2);
VTK_MODULE_INIT(vtkRenderingVolumeOpenGL2);

namespace
{
void CountError(vtkObject*, unsigned long, void* clientData, void*)
{
  ++*static_cast<int*>(clientData);
}
}

int main(int argc, char* argv[])
{
  const std::string data = bcctest::DataDir(argc, argv);
  const std::string temp = bcctest::TempDir(argc, argv);
  vtkNew<vtkRenderWindow> keeper; // one window for the whole test (Xvfb resets)
  keeper->SetOffScreenRendering(1);
  keeper->SetSize(8, 8);
  keeper->Render();

  vtkNew<vtkBCCAnalyticSource> source;
  source->SetFieldType(vtkBCCAnalyticField::MARSCHNER_LOBB);
  source->SetLatticeToBCC();
  source->SetDimensions(45, 45, 90);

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
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(colour);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.1);
  property->SetInterpolationTypeToLinear();

  vtkNew<vtkBCCGPURayCastMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(200, 200);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(2.4, 2.0, 2.5);
  camera->SetViewUp(0, 0, 1);
  camera->SetParallelProjection(1);
  camera->SetParallelScale(1.5);
  camera->SetClippingRange(0.5, 10.0);

  // The bounds are the lattice's: the odd planes reach x = y = 1.
  source->Update();
  const double* bounds = mapper->GetBounds();
  std::printf("bounds %g %g %g %g %g %g\n", bounds[0], bounds[1], bounds[2], bounds[3],
    bounds[4], bounds[5]);
  BCC_CHECK(std::abs(bounds[1] - 1.0) < 1e-9 && std::abs(bounds[3] - 1.0) < 1e-9);

  struct Case
  {
    const char* Name;
    int Scheme;
    bool MIP;
  };
  const Case cases[] = { { "Barycentric", vtkBCCInterpolatorFactory::BARYCENTRIC, false },
    { "QuinticBoxSpline", vtkBCCInterpolatorFactory::QUINTIC_BOX_SPLINE, false },
    { "Barycentric_MIP", vtkBCCInterpolatorFactory::BARYCENTRIC, true } };
  for (const Case& c : cases)
  {
    mapper->SetScheme(c.Scheme);
    if (c.MIP)
    {
      mapper->SetBlendModeToMaximumIntensity();
    }
    window->Render();
    const std::string name = std::string("TestBCCGPURayCastMapper_") + c.Name;
    vtkNew<vtkTesting> testing;
    testing->AddArgument("-V");
    testing->AddArgument((data + "/Baseline/" + name + ".png").c_str());
    testing->AddArgument("-T");
    testing->AddArgument(temp.c_str());
    testing->SetRenderWindow(window);
    const int result = testing->RegressionTest(15.0);
    std::printf("%s: regression %s\n", name.c_str(), result == vtkTesting::PASSED ? "passed" : "FAILED");
    BCC_CHECK(result == vtkTesting::PASSED);
  }

  // A scheme without a GPU form is an error, not a Cartesian image.
  int errors = 0;
  vtkNew<vtkCallbackCommand> counter;
  counter->SetCallback(CountError);
  counter->SetClientData(&errors);
  mapper->AddObserver(vtkCommand::ErrorEvent, counter);
  mapper->SetScheme(vtkBCCInterpolatorFactory::BILINEAR);
  window->Render();
  std::printf("bilinear: %d error(s)\n", errors);
  BCC_CHECK(errors > 0);
  BCC_CHECK(!vtkBCCGPURayCastMapper::IsSchemeSupported(vtkBCCInterpolatorFactory::BILINEAR));
  return bcctest::Finish("TestBCCGPURayCastMapper");
}
