#pragma once
#include "MeshLoader.h"

#include <vector>

namespace qv {
using LoadedMeshList = std::vector<LoadedMesh>;
}
