/**
 * @class   vtkBCCVolumeRepresentation
 * @brief   ParaView volume representation of image data drawn by the BCC mappers
 *
 * The "BCC Volume" representation of the BCCVolume plugin: a
 * vtkImageVolumeRepresentation whose volume mapper is one of the suite's,
 * chosen by MapperType: GPU_RAY_CAST (default, vtkBCCGPURayCastMapper: VTK's
 * GPU ray caster sampling the BCC reconstruction, with all of its blend
 * modes, cropping and 2D transfer functions), PROJECTED_TETRAHEDRA
 * (vtkBCCProjectedTetrahedraMapper), CPU_RAY_CAST (vtkBCCRayCastMapper,
 * the reference) or TEXTURE_SLICING (vtkBCCTextureSlicingMapper: 3D or 2D
 * texture slicing, thesis chapter 4). Switching keeps the vtkVolumeMapper settings ParaView
 * forwarded (blend mode, cropping). Everything else is ParaView's: the colour
 * array, the colour and opacity transfer functions (the LookupTable and
 * ScalarOpacityFunction that ParaView's colour-map editor edits),
 * ScalarOpacityUnitDistance and Shade/Ambient/Diffuse/Specular/SpecularPower
 * reach the mapper through the representation's vtkVolumeProperty as for
 * the stock "Volume" representation. The mappers' own settings (the
 * reconstruction scheme of the ray casters; the projected-tetrahedra optical
 * model, shading model, visibility order, pre-integration table sizes,
 * gradients) are forwarded by the setters below, and the projected-tetrahedra
 * statistics are readable (information properties in the proxy).
 *
 * ParaView hands the mapper a plain vtkImageData; what makes it BCC is the
 * lattice description in its field data ("BCCLattice",
 * vtkBCCImageData::HasLatticeDescription), which the mapper checks itself:
 * BCC volumes are drawn on their Delaunay tetrahedra, Cartesian ones on the
 * 5-tetrahedra split of their cubes. The superclass's cache is a
 * vtkImageData::ShallowCopy of the input, which keeps field data; this class
 * only corrects the bounds that ParaView uses for the outline, the camera
 * and ordered compositing, which vtkImageData computes without the half
 * shift of a BCC volume's odd planes.
 *
 * Only vtkImageData inputs are accepted (no rectilinear grids or composite
 * data: the mapper draws one image).
 *
 * Distributed rendering (pvbatch/pvserver with MPI): the representation asks
 * for PieceGhostLevels ghost levels, keeps the ghost planes (the superclass
 * would crop them) and reports the piece's owned region
 * (vtkBCCVolumeMapperHelper::GetOwnedBounds) as its bounds, by which
 * ParaView orders the pieces for compositing. The GPU ray caster draws
 * exactly that region and the projected tetrahedra the tetrahedra the piece
 * owns (bcc::PieceOwnership), both reconstructing from the ghost planes, so
 * the composited image matches the serial one without a seam (within the
 * 8-bit rounding of the composite; with the view's UseFXAA on, ParaView
 * antialiases the parallel image, volumes included, but not the serial one).
 * A Cartesian piece keeps the superclass's cropping and the GPU ray caster
 * samples the serial ray's grid on it (the representation passes the whole
 * extent). CPU ray casting and texture slicing are refused on pieces with an
 * error.
 *
 * @sa vtkBCCProjectedTetrahedraMapper vtkImageVolumeRepresentation
 */
#ifndef vtkBCCVolumeRepresentation_h
#define vtkBCCVolumeRepresentation_h

#include "vtkBCCParaViewRenderingModule.h" // For export macro
#include "vtkImageVolumeRepresentation.h"
#include "vtkSmartPointer.h" // For the mappers

class vtkBCCGPURayCastMapper;
class vtkBCCProjectedTetrahedraMapper;
class vtkBCCRayCastMapper;
class vtkBCCTextureSlicingMapper;

class VTKBCCPARAVIEWRENDERING_EXPORT vtkBCCVolumeRepresentation
  : public vtkImageVolumeRepresentation
{
public:
  static vtkBCCVolumeRepresentation* New();
  vtkTypeMacro(vtkBCCVolumeRepresentation, vtkImageVolumeRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum MapperTypes
  {
    GPU_RAY_CAST = 0,
    PROJECTED_TETRAHEDRA = 1,
    CPU_RAY_CAST = 2,
    TEXTURE_SLICING = 3
  };

  ///@{
  /** The mapper that draws the volume (MapperTypes, default GPU_RAY_CAST). */
  void SetMapperType(int type);
  int GetMapperType() { return this->MapperType; }
  ///@}

  ///@{
  /**
   * The reconstruction scheme of the ray casters (vtkBCCInterpolatorFactory
   * numbering; default the GPU ray caster's). Schemes without a GPU form
   * are refused by vtkBCCGPURayCastMapper with an error when drawn.
   */
  void SetScheme(int scheme);
  /** Gradient source of the GPU ray caster (vtkBCCGPURayCastMapper::GradientSources). */
  void SetGPUGradientSource(int source);
  ///@}

  ///@{
  /**
   * Forwarded to vtkBCCTextureSlicingMapper (Mode, Classification,
   * SliceSpacing, MultiTextureBlending, ToneShading, ShearAlongView; see
   * there). The Scheme
   * above reaches its 3D mode too.
   */
  void SetSlicingMode(int mode);
  void SetSlicingClassification(int classification);
  void SetSliceSpacing(double spacing);
  void SetMultiTextureBlending(int on);
  void SetToneShading(int on);
  void SetShearAlongView(int on);
  ///@}

  ///@{
  /**
   * Forwarded to vtkBCCProjectedTetrahedraMapper (see there for the values
   * and defaults).
   */
  void SetOpticalModel(int model);
  void SetShadingModel(int model);
  void SetVisibilityOrder(int order);
  void SetPreIntegrationScalarResolution(int resolution);
  void SetPreIntegrationLengthResolution(int resolution);
  void SetShadingExtinction(double extinction);
  /** Also the CPU ray caster's GradientMethod. */
  void SetGradientMethod(int method);
  /** Also the CPU ray caster's and texture slicing's GradientArrayName. */
  void SetGradientArrayName(const char* name);
  ///@}

  ///@{
  /** The mappers (each created on first use). */
  vtkBCCProjectedTetrahedraMapper* GetBCCMapper();
  vtkBCCGPURayCastMapper* GetGPUMapper();
  vtkBCCRayCastMapper* GetCPUMapper();
  vtkBCCTextureSlicingMapper* GetSlicingMapper();
  ///@}

  ///@{
  /**
   * State of the last frame: 1 when the input was drawn as a BCC lattice, 0
   * for Cartesian data (or nothing drawn yet); the projected-tetrahedra
   * mapper's tetrahedra, those of non-zero opacity, those drawn in its last
   * frame, and the time of the current mapper's last Render() in seconds.
   */
  int GetRenderingBCC();
  vtkIdType GetNumberOfTetrahedra();
  vtkIdType GetNumberOfVisibleTetrahedra();
  vtkIdType GetNumberOfDrawnTetrahedra();
  double GetLastRenderTime();
  ///@}

  /**
   * Ghost levels requested from the input when it is split into pieces
   * (ParaView with MPI): the schemes of the ray caster read at most two planes
   * beyond a sample and the projected tetrahedra's gradients (central
   * differences on the own sub-lattice) two beyond a vertex of an owned
   * tetrahedron, which reach one plane past the owned range.
   */
  static constexpr int PieceGhostLevels = 3;

protected:
  vtkBCCVolumeRepresentation();
  ~vtkBCCVolumeRepresentation() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(
    vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  int MapperType = GPU_RAY_CAST;
  int Scheme = -1; // -1: each ray caster's default
  vtkSmartPointer<vtkBCCProjectedTetrahedraMapper> ProjectedTetrahedra;
  vtkSmartPointer<vtkBCCGPURayCastMapper> GPURayCast;
  vtkSmartPointer<vtkBCCRayCastMapper> CPURayCast;
  vtkSmartPointer<vtkBCCTextureSlicingMapper> TextureSlicing;

  vtkBCCVolumeRepresentation(const vtkBCCVolumeRepresentation&) = delete;
  void operator=(const vtkBCCVolumeRepresentation&) = delete;
};

#endif
