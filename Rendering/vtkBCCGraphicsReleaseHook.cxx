#include "vtkBCCGraphicsReleaseHook.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkBCCGraphicsReleaseHook);

//------------------------------------------------------------------------------
void vtkBCCGraphicsReleaseHook::ReleaseGraphicsResources(vtkWindow* window)
{
  // The window's callback calls this (virtually) while it releases; a direct
  // call goes through that callback and back here. The owner is told once.
  if (this->OnRelease && window && !this->Notifying)
  {
    this->Notifying = true;
    this->OnRelease(window);
    this->Notifying = false;
  }
  this->Superclass::ReleaseGraphicsResources(window);
}
