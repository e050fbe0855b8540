/**
 * @class   vtkBCCTextureLimits
 * @brief   refusal of 3D textures that the OpenGL driver cannot hold (private)
 *
 * Every 3D texture a BCC mapper uploads (the GPU ray caster's sample,
 * coefficient and occupancy textures, texture slicing's volume textures,
 * 2D stacks and pre-integration table, the projected-tetrahedra tables) is
 * checked twice:
 * - up front, its dimensions against the driver's GL_MAX_3D_TEXTURE_SIZE
 *   (a 2D array texture: GL_MAX_TEXTURE_SIZE and GL_MAX_ARRAY_TEXTURE_LAYERS),
 *   before anything is copied for the upload;
 * - at the allocation, the driver's error flag (GL_OUT_OF_MEMORY: there is no
 *   query for a driver's largest texture in bytes, and Mesa's llvmpipe, which
 *   keeps textures in host memory, fails allocations far below its side limit).
 *   vtkTextureObject::Create3DFromRaw and Allocate3D return true even then,
 *   and a texture without storage reads as zero: a silently wrong image.
 *   Create3D() reads the flag after its own upload; a texture that a VTK
 *   superclass allocates is probed first (Probe(): the same dimensions and
 *   format allocated without data and released).
 * A failed check is one refusal text that names the texture, its texels and
 * bytes, the limit and the remedy; the mapper reports it with one
 * vtkErrorMacro and draws nothing.
 *
 * Testing hooks (environment variables read at every check, for tests of the
 * refusals on any machine; not for production use):
 * - VTKBCC_MAX_3D_TEXTURE_SIZE=N lowers the side limits to at most N texels;
 * - VTKBCC_MAX_TEXTURE_BYTES=B makes every texture above B bytes fail as if
 *   the driver had reported GL_OUT_OF_MEMORY.
 *
 * No OpenGL types in this header; not a vtkObject, neither installed nor
 * wrapped.
 *
 * @sa vtkBCCGPURayCastMapper vtkBCCTextureSlicingMapper vtkBCCProjectedTetrahedraMapper
 */
#ifndef vtkBCCTextureLimits_h
#define vtkBCCTextureLimits_h

#include <string> // For the refusal texts

class vtkOpenGLRenderWindow;
class vtkTextureObject;

class vtkBCCTextureLimits
{
public:
  /** A texture a mapper is about to allocate. */
  struct Texture
  {
    /** Its name in the refusal, e.g. "The GPU ray caster's volume texture". */
    std::string Name;
    /** Texels along x, y, z (a 2D array texture: width, height, layers). */
    int Dims[3] = { 0, 0, 0 };
    int Components = 1;
    /** The VTK type of a component as uploaded (VTK_UNSIGNED_CHAR, VTK_FLOAT, ...). */
    int ScalarType = 0;
    /** A 2D array texture (GL_TEXTURE_2D_ARRAY) rather than a 3D texture. */
    bool Array2D = false;
    /** What the mapper does instead (the refusal's second part). */
    std::string Consequence = "nothing was drawn";
    /** What the user can do, e.g. "Render a smaller volume (...)." */
    std::string Remedy;

    /** Its bytes in the driver's format (64-bit types are uploaded as float). */
    double Bytes() const;
  };

  /** "" when the dimensions are within the driver's (and the hook's) limits, else the refusal. */
  static std::string DimensionRefusal(vtkOpenGLRenderWindow* window, const Texture& texture);

  /**
   * DimensionRefusal(), then a texture of the same dimensions and format
   * allocated without data and released again: "" when the driver could
   * allocate it, else the refusal. For textures a superclass uploads.
   */
  static std::string Probe(vtkOpenGLRenderWindow* window, const Texture& texture);

  /**
   * DimensionRefusal(), then texture->Create3DFromRaw(dims, components,
   * ScalarType, data) with the driver's error flag read after it: "" on
   * success, else the refusal (the texture's storage is released).
   */
  static std::string Create3D(vtkTextureObject* object, const Texture& texture, void* data);

  ///@{
  /**
   * For uploads that call OpenGL themselves: ClearErrors() before the
   * allocation, AllocationRefusal() after it ("" when the driver reported no
   * error and the bytes hook does not apply).
   */
  static void ClearErrors();
  static std::string AllocationRefusal(const Texture& texture);
  ///@}
};

#endif
