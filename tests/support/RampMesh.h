// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The test square for colouring (issue 15): [-1,1]^2 in z = 0, facing the
// default camera, as ASCII PLY with a point property t = (x + 1) / 2 (0 on
// the left edge, 1 on the right) and a face property "side" (0 on the left
// half, 1 on the right). Header-only; shared by the batch, window and
// ParaView colouring tests.
#include <string>

namespace qvtest {

struct RampOptions {
  int n = 16;               // cells a side
  bool triangles = false;   // two triangles per cell instead of a quad
  bool nanAtCentre = false; // the centre vertex's t is NaN (n even)
};

inline std::string rampPly(const RampOptions& o = {}) {
  const int n = o.n;
  std::string v, f;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const bool nan = o.nanAtCentre && i == n / 2 && j == n / 2;
      v += std::to_string(2.0 * i / n - 1.0) + " " + std::to_string(2.0 * j / n - 1.0) + " 0 " +
           (nan ? std::string("nan") : std::to_string(static_cast<double>(i) / n)) + "\n";
    }
  }
  int faces = 0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const std::string a = std::to_string(j * (n + 1) + i),
                        b = std::to_string(j * (n + 1) + i + 1),
                        c = std::to_string((j + 1) * (n + 1) + i + 1),
                        d = std::to_string((j + 1) * (n + 1) + i);
      const std::string side = i < n / 2 ? " 0\n" : " 1\n";
      if (o.triangles) {
        f += "3 " + a + " " + b + " " + c + side + "3 " + a + " " + c + " " + d + side;
        faces += 2;
      } else {
        f += "4 " + a + " " + b + " " + c + " " + d + side;
        ++faces;
      }
    }
  }
  return "ply\nformat ascii 1.0\nelement vertex " + std::to_string((n + 1) * (n + 1)) +
         "\nproperty float x\nproperty float y\nproperty float z\nproperty float t\n"
         "element face " +
         std::to_string(faces) +
         "\nproperty list uchar int vertex_indices\nproperty int side\nend_header\n" + v + f;
}

} // namespace qvtest
