// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The mapper every quatview surface is drawn with: VTK's OpenGL polydata
// mapper with its index buffers rebuilt only when the cells change.
//
// VTK 9.1 keys the index-buffer cache on a state that still holds the
// polydata's and the mapper's modification times from the cell-texture
// check before it, so any new lookup table or array (another colormap, range
// or field) rebuilt the triangle indices too: at 2M triangles that was most
// of the cost of a recolour. Upstream VTK fixed it the same way after 9.1
// (f584c17a6c, "reset TempState before building the IBO cache key"); drop
// this class when the VTK we build on has that fix.
#include <vtkOpenGLPolyDataMapper.h>

class vtkQuatviewSurfaceMapper : public vtkOpenGLPolyDataMapper {
public:
  static vtkQuatviewSurfaceMapper* New();
  vtkTypeMacro(vtkQuatviewSurfaceMapper, vtkOpenGLPolyDataMapper)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkQuatviewSurfaceMapper(const vtkQuatviewSurfaceMapper&) = delete;
  void operator=(const vtkQuatviewSurfaceMapper&) = delete;

  // How many times the index buffers were built (tests check that a
  // recolour builds none).
  vtkGetMacro(IndexBufferBuilds, int);

protected:
  vtkQuatviewSurfaceMapper() = default;
  ~vtkQuatviewSurfaceMapper() override = default;

  void BuildIBO(vtkRenderer* ren, vtkActor* act, vtkPolyData* poly) override;

private:
  int IndexBufferBuilds = 0;
};
