/**
 * @class   vtkBCCGraphicsReleaseHook
 * @brief   tells a mapper that a render window releases its graphics resources
 *
 * VTK frees the OpenGL objects of a context through the callbacks registered
 * with the vtkOpenGLRenderWindow (vtkOpenGLRenderWindow::Resources), which the
 * window calls from ReleaseGraphicsResources (Finalize, a remapped window,
 * its destruction) while the context is still current. The renderer's props
 * only reach the mapper each of them holds now: a mapper taken off its
 * vtkVolume (vtkVolume::SetMapper with another mapper, ParaView's Mapper
 * property) is not told, and its textures, buffers and programs outlive the
 * context they were made in. VTK's classes register such a callback
 * (vtkOpenGLResourceFreeCallback), whose header this SDK does not install.
 *
 * This hook is a vtkTextureObject that never allocates a texture: Watch()
 * registers it with a window as every texture object registers itself, and
 * when the window releases its resources the hook calls OnRelease with that
 * window, in the window's context, so the mapper frees its objects there and
 * forgets the context. A released window registers again at the next Watch().
 * Private to BCC::Rendering (neither installed nor wrapped).
 */
#ifndef vtkBCCGraphicsReleaseHook_h
#define vtkBCCGraphicsReleaseHook_h

#include "vtkTextureObject.h"

#include <functional> // For the callback

class vtkBCCGraphicsReleaseHook : public vtkTextureObject
{
public:
  static vtkBCCGraphicsReleaseHook* New();
  vtkTypeMacro(vtkBCCGraphicsReleaseHook, vtkTextureObject);

  /** Called with the window whose resources are being released (its context current). */
  std::function<void(vtkWindow*)> OnRelease;

  /** Registers the hook with `window` (again after a release; nothing when registered). */
  void Watch(vtkOpenGLRenderWindow* window) { this->SetContext(window); }

  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkBCCGraphicsReleaseHook() = default;
  ~vtkBCCGraphicsReleaseHook() override = default;

private:
  bool Notifying = false;

  vtkBCCGraphicsReleaseHook(const vtkBCCGraphicsReleaseHook&) = delete;
  void operator=(const vtkBCCGraphicsReleaseHook&) = delete;
};

#endif
