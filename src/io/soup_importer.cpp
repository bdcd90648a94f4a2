#include "soup_importer.hpp"

namespace jetridge::io_detail {

OpenMesh::VertexHandle SoupImporter::push_vertex(double x, double y, double z) {
  soup_.positions.insert(soup_.positions.end(), {x, y, z});
  soup_.normals.insert(soup_.normals.end(), {0.0, 0.0, 0.0});
  soup_.normal_set.push_back(0);
  return OpenMesh::VertexHandle(static_cast<int>(soup_.num_vertices() - 1));
}

void SoupImporter::set_point(OpenMesh::VertexHandle v, const OpenMesh::Vec3f& p) {
  if (!valid(v)) return;
  for (int k = 0; k < 3; ++k) soup_.positions[3 * v.idx() + k] = p[k];
}

void SoupImporter::store_normal(OpenMesh::VertexHandle v, double x, double y, double z) {
  if (!valid(v)) return;
  double* n = &soup_.normals[3 * v.idx()];
  n[0] = x, n[1] = y, n[2] = z;
  soup_.normal_set[v.idx()] = 1;
}

// Indices are recorded as delivered, even invalid ones: validation reports them.
OpenMesh::FaceHandle SoupImporter::add_face(const VHandles& corners) {
  for (const auto& v : corners) soup_.corners.push_back(v.idx());
  soup_.polygon_end.push_back(soup_.corners.size());
  return OpenMesh::FaceHandle(static_cast<int>(soup_.num_polygons() - 1));
}

void SoupImporter::reserve(unsigned int nv, unsigned int, unsigned int nf) {
  // Headers can lie; cap what a bogus count can make us allocate up front.
  constexpr unsigned int cap = 1u << 24;
  soup_.positions.reserve(3 * std::size_t(std::min(nv, cap)));
  soup_.polygon_end.reserve(std::min(nf, cap));
  soup_.corners.reserve(3 * std::size_t(std::min(nf, cap)));
}

}  // namespace jetridge::io_detail
