// SPDX-License-Identifier: BSD-3-Clause
#include "vtkQuatviewSurfaceMapper.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkQuatviewSurfaceMapper);

void vtkQuatviewSurfaceMapper::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "IndexBufferBuilds: " << this->IndexBufferBuilds << "\n";
}

void vtkQuatviewSurfaceMapper::BuildIBO(vtkRenderer* ren, vtkActor* act, vtkPolyData* poly) {
  // The superclass appends what the indices depend on (the cell arrays'
  // times, representation, edge flags, edges drawn) to TempState and
  // rebuilds when that differs from the last build; starting it empty
  // leaves only those in the key.
  this->TempState.Clear();
  vtkStateStorage before;
  before = this->IBOBuildState; // (no copy constructor)
  this->Superclass::BuildIBO(ren, act, poly);
  if (this->IBOBuildState != before) {
    ++this->IndexBufferBuilds;
  }
}
