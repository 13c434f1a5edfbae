#include "render/meshes.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <stdexcept>

namespace tandem::render {

void TriangleMesh::add_triangle(const float p[3][3], const float n[3], const float c[3]) {
  for (int v = 0; v < 3; ++v) {
    positions.insert(positions.end(), p[v], p[v] + 3);
    normals.insert(normals.end(), n, n + 3);
    colours.insert(colours.end(), c, c + 3);
  }
}

TriangleMesh load_mesh(const std::filesystem::path& file) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_GenNormals);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw std::runtime_error(file.string() + ": cannot read the mesh (" +
                             importer.GetErrorString() + ")");
  TriangleMesh out;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    aiColor4D diffuse(0.6f, 0.6f, 0.6f, 1.0f);
    if (mesh->mMaterialIndex < scene->mNumMaterials)
      scene->mMaterials[mesh->mMaterialIndex]->Get(AI_MATKEY_COLOR_DIFFUSE, diffuse);
    const float c[3] = {diffuse.r, diffuse.g, diffuse.b};
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      float p[3][3];
      float n[3] = {0, 0, 1};
      for (int v = 0; v < 3; ++v) {
        const aiVector3D& q = mesh->mVertices[face.mIndices[v]];
        p[v][0] = q.x;
        p[v][1] = q.y;
        p[v][2] = q.z;
      }
      if (mesh->HasNormals()) {
        const aiVector3D& q = mesh->mNormals[face.mIndices[0]];
        n[0] = q.x;
        n[1] = q.y;
        n[2] = q.z;
      }
      out.add_triangle(p, n, c);
    }
  }
  if (out.vertices() == 0) throw std::runtime_error(file.string() + ": the mesh has no triangles");
  return out;
}

namespace {

// A URDF collision box as twelve triangles in its link's frame.
void add_box(TriangleMesh& mesh, const twin::Box& b) {
  const float grey[3] = {0.6f, 0.6f, 0.62f};
  const double cr = std::cos(b.rpy[0]), sr = std::sin(b.rpy[0]), cp = std::cos(b.rpy[1]),
               sp = std::sin(b.rpy[1]), cy = std::cos(b.rpy[2]), sy = std::sin(b.rpy[2]);
  // R = Rz(yaw) Ry(pitch) Rx(roll), as URDF's rpy.
  const double r[3][3] = {{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
                          {sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr},
                          {-sp, cp * sr, cp * cr}};
  const auto corner = [&](int sx, int sy2, int sz, float out[3]) {
    const double l[3] = {sx * b.size[0] / 2, sy2 * b.size[1] / 2, sz * b.size[2] / 2};
    for (int k = 0; k < 3; ++k)
      out[k] = static_cast<float>(b.origin[k] + r[k][0] * l[0] + r[k][1] * l[1] + r[k][2] * l[2]);
  };
  for (int axis = 0; axis < 3; ++axis) {
    for (const int side : {-1, 1}) {
      int s[4][3];
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const int us[4] = {-1, 1, 1, -1}, vs[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        s[k][axis] = side;
        s[k][u] = us[k];
        s[k][v] = vs[k];
      }
      float q[4][3];
      for (int k = 0; k < 4; ++k) corner(s[k][0], s[k][1], s[k][2], q[k]);
      float n[3];
      for (int k = 0; k < 3; ++k) n[k] = static_cast<float>(side * r[k][axis]);
      const float t1[3][3] = {
          {q[0][0], q[0][1], q[0][2]}, {q[1][0], q[1][1], q[1][2]}, {q[2][0], q[2][1], q[2][2]}};
      const float t2[3][3] = {
          {q[0][0], q[0][1], q[0][2]}, {q[2][0], q[2][1], q[2][2]}, {q[3][0], q[3][1], q[3][2]}};
      mesh.add_triangle(t1, n, grey);
      mesh.add_triangle(t2, n, grey);
    }
  }
}

}  // namespace

MachineMeshes load_machine_meshes(const std::filesystem::path& dir, const twin::Chain& chain) {
  MachineMeshes out;
  for (const twin::LinkGeometry& link : chain.links) {
    const std::filesystem::path file = dir / (link.name + ".obj");
    if (std::filesystem::exists(file)) {
      out.links[link.name] = load_mesh(file);
    } else if (!link.boxes.empty()) {
      TriangleMesh& m = out.links[link.name];
      for (const twin::Box& b : link.boxes) add_box(m, b);
      out.from_boxes.push_back(link.name);
    }
  }
  return out;
}

}  // namespace tandem::render
