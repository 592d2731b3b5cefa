#pragma once
#include "meshio/MeshLoader.h"

#include <vector>

namespace qv {
using LoadedMeshList = std::vector<LoadedMesh>;
}
