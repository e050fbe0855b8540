/**
 * @class   vtkBCCVolumeMapperHelper
 * @brief   what every BCC volume mapper needs, held by the mapper
 *
 * Held by each BCC volume mapper (composition, so that a mapper may derive
 * from a VTK mapper such as vtkOpenGLGPUVolumeRayCastMapper); it reads the
 * mapper's input and scalar selection and reports errors as that mapper.
 * Not a vtkObject, not wrapped.
 * - GetLattice(): whether an image is BCC (vtkBCCImageData or the lattice
 *   description), its first plane's parity (absolute k mod 2), cube edges and
 *   equivalent Cartesian spacing.
 * - ComputeBounds(): the samples' bounds, the odd planes' half shift included.
 * - PrepareInput(): one error per refusal, in the same order on every mapper.
 * - CollectLights(): the renderer's switched-on lights by VTK's rule
 *   (positional lights are point lights without attenuation or cone); a white
 *   headlight (Headlight()) when none is on.
 * - HasContinuousGradient() and EstimateGradients(): the one rule of the
 *   mappers' default gradient source. Shading with a derivative that jumps
 *   across cells draws the cells on flat surfaces of real scans, so such
 *   schemes shade with gradients estimated at the samples
 *   (vtkBCCGradientFilter on BCC, central differences on Cartesian data) and
 *   reconstructed like the scalars (docs/shading.md).
 * - FrameProgress: a first frame's set-up reported as VTK's executive
 *   reports a filter (StartEvent, progress rising to 1.0 with a stage text,
 *   EndEvent); a frame that sets nothing up reports nothing.
 *
 * @sa vtkBCCRayCastMapper vtkBCCProjectedTetrahedraMapper vtkBCCImageData
 */
#ifndef vtkBCCVolumeMapperHelper_h
#define vtkBCCVolumeMapperHelper_h

#include "vtkBCCRenderingModule.h" // For export macro
#include "vtkSmartPointer.h"       // For the lattice view

#include <string> // For the stage texts
#include <vector> // For the lights

class vtkAlgorithm;
class vtkBCCImageData;
class vtkCallbackCommand;
class vtkCamera;
class vtkCommand;
class vtkDataArray;
class vtkDataObject;
class vtkImageData;
class vtkMatrix4x4;
class vtkObject;
class vtkRenderer;
class vtkRenderWindow;
class vtkVolumeMapper;

class VTKBCCRENDERING_EXPORT vtkBCCVolumeMapperHelper
{
public:
  /** The helper of `mapper` (not owned; the mapper holds the helper). */
  explicit vtkBCCVolumeMapperHelper(vtkVolumeMapper* mapper);

  /** The lattice of a volume. */
  struct Lattice
  {
    /** True for a BCC volume (the lattice description is present). */
    bool IsBCC = false;
    /** The vtkBCCImageData view of a BCC volume; nullptr on Cartesian data. */
    vtkSmartPointer<vtkBCCImageData> View;
    /** BCC: absolute extent index k of the first plane mod 2 (0 primary, 1
     * secondary), i.e. the relative index of the first primary plane. 0 on
     * Cartesian data. */
    int FirstPlaneParity = 0;
    /** Edges of the lattice's cube per axis: (sx, sy, 2 sz) on BCC (the cube
     * edge T of both sub-lattices on a true BCC lattice), the spacing on
     * Cartesian data. */
    double CubeEdge[3] = { 1.0, 1.0, 1.0 };
    /** Spacing of the Cartesian grid of the same quality: CubeEdge / sqrt(2)
     * on BCC (Theussl et al. 2001), the spacing on Cartesian data. */
    double EquivalentCartesianSpacing[3] = { 1.0, 1.0, 1.0 };

    /** The smallest cube edge (T on a true BCC lattice). */
    double GetSmallestCubeEdge() const;
  };

  /** True when `object` is a BCC volume (vtkBCCImageData::HasLatticeDescription). */
  static bool IsBCC(vtkDataObject* object);

  /** The lattice of `image` (a default, Cartesian Lattice for nullptr). */
  static Lattice GetLattice(vtkImageData* image);

  /** Bounds of the samples of `image`, the odd planes' half shift included on BCC. */
  static void GetSampleBounds(vtkImageData* image, double bounds[6]);

  /**
   * The region a piece of a split volume draws (its ghost planes only feed
   * the reconstruction): the sample bounds, cut on each side where ghost
   * planes lie beyond the piece's zero extent (vtkBCCImageData::
   * GetPieceOwnership) at the position of the first / last owned index on the
   * primary sub-lattice (origin + index * spacing). Neighbouring pieces share
   * that plane, so their regions tile the serial sample bounds without gap or
   * overlap. The sample bounds for a volume without ghost points. Returns
   * false (bounds: the sample bounds) when the ghost points leave no box.
   */
  static bool GetOwnedBounds(vtkImageData* image, double bounds[6]);

  /** True when `image` is a piece of a split volume (it has ghost samples). */
  static bool IsPiece(vtkImageData* image);

  /**
   * The mapper's bounds: updates its input algorithm, then the sample bounds
   * of its input; uninitialised without a vtkImageData input or points.
   * Returns `bounds`.
   */
  double* ComputeBounds(double bounds[6]);

  /** What PrepareInput() found. */
  struct Input
  {
    vtkImageData* Image = nullptr;
    /** The mapper's point scalars (nullptr when they were not required and are missing). */
    vtkDataArray* Scalars = nullptr;
  };

  /**
   * Updates and checks the mapper's input in this order: Update() of the input
   * algorithm, a vtkImageData input, points, and (when `requireScalars`) point
   * scalars selected by the mapper's ScalarMode. Reports an error as the mapper
   * and returns false at the first refusal.
   */
  bool PrepareInput(bool requireScalars, Input& input);

  /**
   * The range of the finite values of `component` of `scalars`; false (and
   * `range` untouched) when no value is finite.
   */
  static bool GetFiniteRange(vtkDataArray* scalars, int component, double range[2]);

  /** A light in a mapper's frame (see the class comment for the rule). */
  struct Light
  {
    bool Positional = false;
    /** Unit direction towards the light (directional), or its position. */
    double Vector[3] = { 0.0, 0.0, 1.0 };
    double Diffuse[3] = { 1.0, 1.0, 1.0 };  // colour times intensity
    double Specular[3] = { 1.0, 1.0, 1.0 }; // colour times intensity
  };

  /**
   * The renderer's switched-on lights of positive intensity in the frame of
   * `worldToTarget` (directions by its 3x3 part, normalised; positions by the
   * full matrix); the Headlight() of the renderer's active camera when none
   * is on.
   */
  static std::vector<Light> CollectLights(vtkRenderer* renderer, vtkMatrix4x4* worldToTarget);

  /** A white directional light from the camera towards its focal point. */
  static Light Headlight(vtkCamera* camera, vtkMatrix4x4* worldToTarget);

  /**
   * True when the exact derivative of the scheme `scheme`
   * (vtkBCCInterpolatorFactory numbering) is continuous, so that shading with
   * it shows no cell structure: QUINTIC_BOX_SPLINE (and its _PROJECTION,
   * _PROJECTION_FIR variants), TWO_LATTICE_CUBIC_BSPLINE, CC_CUBIC_BSPLINE (and _PROJECTION),
   * CC_CATMULL_ROM. False for every other scheme (and unknown numbers).
   */
  static bool HasContinuousGradient(int scheme);

  /**
   * Gradients (3 components, world units, one per point) of component 0 of
   * `scalars` estimated at the samples of `image`: vtkBCCGradientFilter with
   * `method` (vtkBCCGradientFilter::Methods) on a BCC volume, central
   * differences (one-sided at the border) on a Cartesian one. nullptr when
   * the estimate fails (the filter reports why). `progress`, when given,
   * observes the filter's ProgressEvents (FrameProgress::GetForwarder()).
   */
  static vtkSmartPointer<vtkDataArray> EstimateGradients(
    vtkImageData* image, vtkDataArray* scalars, int method, vtkCommand* progress = nullptr);

  /** Direction `d` carried by the 3x3 part of `matrix`, normalised into `out`;
   * returns the length before normalisation. */
  static double TransformDirection(vtkMatrix4x4* matrix, const double d[3], double out[3]);

  /**
   * The progress of one frame of a mapper. The mapper declares the stages
   * its frame may run (AddStage, in order, with a relative cost), and calls
   * Begin() only for a stage that does work this frame (a cache miss): a
   * stage begun gets its cost's share of the progress still to go among
   * itself and the stages after it (the stages passed over give theirs up),
   * so a frame that runs one stage reports it over [0, 1]. The first
   * Begin() fires StartEvent and ProgressEvent 0 (as vtkExecutive does around
   * RequestData); Finish() (or the destructor) reports exactly 1.0 and fires
   * EndEvent, only when a stage began, so a frame that does no set-up reports
   * nothing. Values never decrease. The mapper's progress text names the
   * current stage (reset to none by Finish()). (A modified mapper's own
   * pipeline pass, run by vtkVolume::Update() before the frame as for every
   * VTK mapper, is a StartEvent ... EndEvent pair of its own, with no progress
   * text and no work.)
   *
   * GetForwarder() is a command that maps the ProgressEvents of an object
   * doing a stage's work (call data: a double in [0, 1], as
   * vtkBCCInterpolator::Initialize() and vtkAlgorithm send) into the current
   * stage's range: one bar, not a second one that restarts.
   *
   * Observers of progress may draw elsewhere (a GUI repaints on progress):
   * with a window given, every report keeps its framebuffer bindings and
   * makes its context current again afterwards (the reason VTK's
   * vtkOpenGLProjectedTetrahedraMapper gives for not reporting while drawing).
   */
  class VTKBCCRENDERING_EXPORT FrameProgress
  {
  public:
    FrameProgress(vtkAlgorithm* mapper, vtkRenderWindow* window);
    ~FrameProgress();
    FrameProgress(const FrameProgress&) = delete;
    FrameProgress& operator=(const FrameProgress&) = delete;

    /** Declares a stage (before the first Begin()); returns its id. */
    int AddStage(const std::string& text, double cost);

    /** Starts stage `id` (a later stage than the current one). */
    void Begin(int id);

    /** Reports `fraction` (clamped to [0, 1]) of the current stage. */
    void Report(double fraction);

    /** Forwards the ProgressEvents it observes into the current stage. */
    vtkCommand* GetForwarder();

    /** True once a stage began this frame. */
    bool IsStarted() const { return this->Current >= 0; }

    /** 1.0 and EndEvent when a stage began; nothing otherwise. Idempotent. */
    void Finish();

  private:
    static void Forward(vtkObject*, unsigned long, void* clientData, void* callData);
    void Emit(double value);

    vtkAlgorithm* Mapper;
    vtkRenderWindow* Window;
    std::vector<std::string> Texts;
    std::vector<double> Costs;
    int Current = -1;
    double Last = 0.0;                        // the last value reported
    double StageFrom = 0.0, StageTo = 0.0;    // the current stage's range
    bool Finished = false;
    vtkSmartPointer<vtkCallbackCommand> Forwarder;
  };

private:
  vtkVolumeMapper* Mapper;
};

#endif
