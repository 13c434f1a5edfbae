#pragma once
// Machine meshes: one file per URDF link under assets/meshes/<model>/<link>.obj (the
// model is the URDF file's stem), read with assimp, each in its link's frame with its
// materials' colours. A link without a mesh file is drawn as its collision boxes, so a
// machine whose URDF has no meshes yet still renders.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "twin/machine_spec.hpp"

namespace tandem::render {

/// Triangles with a normal and a colour per vertex (x, y, z / r, g, b; 3 floats each).
struct TriangleMesh {
  std::vector<float> positions, normals, colours;
  [[nodiscard]] std::size_t vertices() const { return positions.size() / 3; }
  void add_triangle(const float p[3][3], const float n[3], const float c[3]);
};

/// A machine's meshes by link name.
struct MachineMeshes {
  std::map<std::string, TriangleMesh> links;
  std::vector<std::string> from_boxes;  ///< links drawn as their collision boxes
};

/// Reads one mesh file; throws std::runtime_error naming the file when assimp cannot.
[[nodiscard]] TriangleMesh load_mesh(const std::filesystem::path& file);

/// Every link of `chain` from `dir` (assets/meshes/<model>), else from its boxes.
[[nodiscard]] MachineMeshes load_machine_meshes(const std::filesystem::path& dir,
                                                const twin::Chain& chain);

}  // namespace tandem::render
