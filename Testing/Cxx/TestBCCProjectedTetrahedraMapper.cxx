// vtkBCCProjectedTetrahedraMapper from C++: VTK regression images (vtkTesting
// against Testing/Data/Baseline) for every optical model on a BCC and a
// Cartesian Marschner-Lobb volume, plus the Table 7.4 statistics (known
// tetrahedron counts), an empty transfer function, opaque geometry in front
// of the volume, and inputs without cells.
#include "BCCTestUtilities.h"

#include "vtkActor.h"
#include "vtkAutoInit.h"
#include "vtkBCCAnalyticField.h"
#include "vtkBCCAnalyticSource.h"
#include "vtkBCCImageData.h"
#include "vtkBCCProjectedTetrahedraMapper.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTesting.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <cstdio>
#include <string>

VTK_MODULE_INIT(vtkRenderingOpenGL2);

namespace
{
vtkSmartPointer<vtkVolumeProperty> MakeProperty(bool empty = false)
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkNew<vtkColorTransferFunction> colour;
  colour->AddRGBPoint(0.0, 0.2, 0.3, 1.0);
  colour->AddRGBPoint(0.5, 0.9, 0.9, 0.9);
  colour->AddRGBPoint(1.0, 1.0, 0.6, 0.2);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.0, 0.0);
  if (!empty)
  {
    opacity->AddPoint(0.35, 0.0);
    opacity->AddPoint(0.5, 0.5);
    opacity->AddPoint(0.65, 0.0);
  }
  opacity->AddPoint(1.0, 0.0);
  property->SetColor(colour);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(0.1);
  return property;
}

void LookAt(vtkCamera* camera)
{
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(2.4, 2.0, 2.5);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetParallelProjection(1);
  camera->SetParallelScale(1.5);
  camera->SetClippingRange(0.5, 10.0);
}

struct Scene
{
  vtkNew<vtkBCCProjectedTetrahedraMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  Scene(vtkImageData* input, vtkVolumeProperty* property)
  {
    this->Mapper->SetInputData(input);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(property);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->SetBackground(0.0, 0.0, 0.0);
    LookAt(this->Renderer->GetActiveCamera());
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(200, 200);
    this->Window->AddRenderer(this->Renderer);
  }
  /** Renders and returns the RGB pixels. */
  vtkSmartPointer<vtkImageData> Shot()
  {
    this->Window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(this->Window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->DeepCopy(grab->GetOutput());
    return image;
  }
};

/** The largest channel value of an RGB image, and the number of lit pixels. */
void Brightness(vtkImageData* image, int& maximum, vtkIdType& lit)
{
  maximum = 0;
  lit = 0;
  vtkDataArray* rgb = image->GetPointData()->GetScalars();
  for (vtkIdType p = 0; p < rgb->GetNumberOfTuples(); ++p)
  {
    int m = 0;
    for (int c = 0; c < 3; ++c)
    {
      m = std::max(m, static_cast<int>(rgb->GetComponent(p, c)));
    }
    maximum = std::max(maximum, m);
    lit += m > 0 ? 1 : 0;
  }
}
}

int main(int argc, char* argv[])
{
  const std::string data = bcctest::DataDir(argc, argv);
  const std::string temp = bcctest::TempDir(argc, argv);
  const char* modelNames[3] = { "Linear", "Exponential", "PreIntegrated" };
  // One window open for the whole test: an X server without -noreset resets
  // when its last client leaves, and a window opened during the reset fails.
  vtkNew<vtkRenderWindow> keeper;
  keeper->SetOffScreenRendering(1);
  keeper->SetSize(8, 8);
  keeper->Render();

  for (int lattice = 0; lattice < 2; ++lattice)
  {
    const bool bcc = lattice == 0;
    vtkNew<vtkBCCAnalyticSource> source;
    source->SetFieldType(vtkBCCAnalyticField::MARSCHNER_LOBB);
    if (bcc)
    {
      source->SetLatticeToBCC();
      source->SetDimensions(45, 45, 90);
    }
    else
    {
      source->SetLatticeToCartesian();
      source->SetDimensions(64, 64, 64);
    }
    source->Update();
    vtkSmartPointer<vtkVolumeProperty> property = MakeProperty();
    Scene scene(source->GetOutput(), property);
    for (int model = 0; model < 3; ++model)
    {
      scene.Mapper->SetOpticalModel(model);
      scene.Window->Render();
      const std::string name = std::string("TestBCCProjectedTetrahedraMapper_") +
        (bcc ? "BCC_" : "CC_") + modelNames[model];
      vtkNew<vtkTesting> testing;
      testing->AddArgument("-V");
      testing->AddArgument((data + "/Baseline/" + name + ".png").c_str());
      testing->AddArgument("-T");
      testing->AddArgument(temp.c_str());
      testing->SetRenderWindow(scene.Window);
      const int result = testing->RegressionTest(15.0);
      std::printf("%s: regression %s\n", name.c_str(), result == vtkTesting::PASSED ? "passed" : "FAILED");
      BCC_CHECK(result == vtkTesting::PASSED);
    }
    // Statistics (thesis Table 7.4): closed-form tetrahedron counts.
    const vtkIdType tetrahedra = scene.Mapper->GetNumberOfTetrahedra();
    const vtkIdType visible = scene.Mapper->GetNumberOfVisibleTetrahedra();
    const vtkIdType complexes = scene.Mapper->GetNumberOfVisibleComplexes();
    std::printf("%s: %lld tetrahedra, %lld visible, %lld visible complexes, %lld virtual, "
                "%lld complex vertices, %lld drawn, structure %lld bytes, thesis estimate %lld bytes\n",
      bcc ? "BCC 45x45x90" : "CC 64^3", static_cast<long long>(tetrahedra),
      static_cast<long long>(visible), static_cast<long long>(complexes),
      static_cast<long long>(scene.Mapper->GetNumberOfVirtualComplexes()),
      static_cast<long long>(scene.Mapper->GetNumberOfComplexVertices()),
      static_cast<long long>(scene.Mapper->GetNumberOfDrawnTetrahedra()),
      static_cast<long long>(scene.Mapper->GetStructureMemorySize()),
      static_cast<long long>(scene.Mapper->GetThesisMemoryEstimate()));
    // BCC n x n x m: 2(n-1)(2n-1)(m-2) + 2(n-1)^2(m-1); CC: 5 per cube.
    BCC_CHECK(tetrahedra == (bcc ? 2LL * 44 * 89 * 88 + 2LL * 44 * 44 * 89 : 5LL * 63 * 63 * 63));
    BCC_CHECK(scene.Mapper->IsRenderingBCC() == bcc);
    BCC_CHECK(visible > 0 && visible < tetrahedra / 2);
    BCC_CHECK(complexes > 0 && visible <= (bcc ? 12 : 5) * complexes && visible >= complexes);
    BCC_CHECK(scene.Mapper->GetNumberOfDrawnTetrahedra() == visible);
    BCC_CHECK(scene.Mapper->GetStructureMemorySize() > 0);
    BCC_CHECK(scene.Mapper->GetThesisMemoryEstimate() > 13 * 45 * 45 * 90 / (bcc ? 1 : 2));

    // Opaque geometry in front of the volume hides it: a red sphere between
    // the camera and the focal point covers the image centre.
    {
      vtkNew<vtkSphereSource> sphere;
      sphere->SetCenter(0.96, 0.8, 1.0);
      sphere->SetRadius(0.3);
      vtkNew<vtkPolyDataMapper> sphereMapper;
      sphereMapper->SetInputConnection(sphere->GetOutputPort());
      vtkNew<vtkActor> actor;
      actor->SetMapper(sphereMapper);
      actor->GetProperty()->SetColor(1.0, 0.0, 0.0);
      actor->GetProperty()->SetAmbient(1.0);
      actor->GetProperty()->SetDiffuse(0.0);
      scene.Renderer->AddActor(actor);
      LookAt(scene.Renderer->GetActiveCamera());
      vtkSmartPointer<vtkImageData> shot = scene.Shot();
      const vtkIdType centre = 100 * 200 + 100;
      vtkDataArray* rgb = shot->GetPointData()->GetScalars();
      std::printf("centre pixel with an opaque sphere in front: %g %g %g\n",
        rgb->GetComponent(centre, 0), rgb->GetComponent(centre, 1), rgb->GetComponent(centre, 2));
      BCC_CHECK(rgb->GetComponent(centre, 0) == 255 && rgb->GetComponent(centre, 1) == 0 &&
        rgb->GetComponent(centre, 2) == 0);
      scene.Renderer->RemoveActor(actor);
    }

    // An empty transfer function draws nothing and keeps no tetrahedra.
    {
      scene.Volume->SetProperty(MakeProperty(true));
      vtkSmartPointer<vtkImageData> shot = scene.Shot();
      int maximum = 0;
      vtkIdType lit = 0;
      Brightness(shot, maximum, lit);
      BCC_CHECK(maximum == 0);
      BCC_CHECK(scene.Mapper->GetNumberOfVisibleTetrahedra() == 0);
      BCC_CHECK(scene.Mapper->GetNumberOfDrawnTetrahedra() == 0);
    }
  }

  // Inputs without cells (one plane) draw nothing and do not fail; two
  // BCC planes already hold tetrahedra.
  for (int planes = 1; planes <= 2; ++planes)
  {
    vtkNew<vtkBCCAnalyticSource> source;
    source->SetFieldType(vtkBCCAnalyticField::MARSCHNER_LOBB);
    source->SetLatticeToBCC();
    source->SetDimensions(20, 20, planes);
    source->Update();
    Scene scene(source->GetOutput(), MakeProperty());
    vtkSmartPointer<vtkImageData> shot = scene.Shot();
    int maximum = 0;
    vtkIdType lit = 0;
    Brightness(shot, maximum, lit);
    std::printf("BCC 20x20x%d: %lld tetrahedra, %lld lit pixels\n", planes,
      static_cast<long long>(scene.Mapper->GetNumberOfTetrahedra()), static_cast<long long>(lit));
    BCC_CHECK(planes == 1 ? scene.Mapper->GetNumberOfTetrahedra() == 0 && lit == 0
                          : scene.Mapper->GetNumberOfTetrahedra() > 0);
  }
  return bcctest::Finish("TestBCCProjectedTetrahedraMapper");
}
