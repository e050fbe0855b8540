/**
 * @class   vtkBCCVolumeRepresentation
 * @brief   ParaView volume representation of image data drawn by the BCC mappers
 *
 * The "BCC Volume" representation of the BCCVolume plugin: a
 * vtkImageVolumeRepresentation whose volume mapper is one of the suite's,
 * chosen by MapperType: GPU_RAY_CAST (default, vtkBCCGPURayCastMapper),
 * PROJECTED_TETRAHEDRA (vtkBCCProjectedTetrahedraMapper), CPU_RAY_CAST
 * (vtkBCCRayCastMapper, the reference) or TEXTURE_SLICING
 * (vtkBCCTextureSlicingMapper). GetActiveMapper() is the one drawing; the
 * accessors named after the mappers give each one. Switching keeps the
 * vtkVolumeMapper settings ParaView forwarded; colour, transfer functions
 * and lighting come through the vtkVolumeProperty as for the stock "Volume"
 * representation, the mappers' own settings through the setters below.
 * ParaView hands the mapper a plain vtkImageData whose field data make it
 * BCC (vtkBCCImageData::HasLatticeDescription); this class corrects the
 * bounds ParaView uses for the outline, the camera and ordered compositing.
 * With MPI it asks for PieceGhostLevels ghost levels and reports the piece's
 * owned region as its bounds; the GPU ray caster and the projected
 * tetrahedra draw only what the piece owns, so the composited image matches
 * the serial one (docs/lattice.md, "Pieces and ghosts"); CPU ray casting and
 * texture slicing refuse pieces with an error.
 *
 * ParaView observes the progress of this representation, not of its mappers,
 * so it reports its mappers' stage-named frame progress as its own.
 *
 * @sa vtkBCCGPURayCastMapper vtkBCCProjectedTetrahedraMapper vtkImageVolumeRepresentation
 */
#ifndef vtkBCCVolumeRepresentation_h
#define vtkBCCVolumeRepresentation_h

#include "vtkBCCParaViewRenderingModule.h" // For export macro
#include "vtkImageVolumeRepresentation.h"
#include "vtkSmartPointer.h" // For the mappers

class vtkAlgorithm;
class vtkBCCGPURayCastMapper;
class vtkBCCProjectedTetrahedraMapper;
class vtkBCCRayCastMapper;
class vtkBCCTextureSlicingMapper;
class vtkVolumeMapper;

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
   * The reconstruction scheme of the ray casters and of 3D texture slicing
   * (vtkBCCInterpolatorFactory numbering, SetScheme of each mapper; default
   * each mapper's, BARYCENTRIC). Schemes without a GPU form are refused by
   * the GPU mappers with an error when drawn.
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
  /**
   * Each of the four mappers, whichever draws (each created on first use and
   * kept, with its settings, while another one draws).
   */
  vtkBCCGPURayCastMapper* GetGPURayCastMapper();
  vtkBCCProjectedTetrahedraMapper* GetProjectedTetrahedraMapper();
  vtkBCCRayCastMapper* GetCPURayCastMapper();
  vtkBCCTextureSlicingMapper* GetTextureSlicingMapper();
  ///@}

  /** The mapper that draws the volume now (the one MapperType selects). */
  vtkVolumeMapper* GetActiveMapper();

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
  /** Forwards `mapper`'s frame progress as the representation's (class doc). */
  void ObserveMapper(vtkAlgorithm* mapper);
  void OnMapperProgress(vtkObject* caller, unsigned long event, void* callData);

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
