// An OpenMesh importer that records what a reader delivers as a raw polygon
// soup, without building a halfedge mesh (which would silently split or drop
// non-manifold faces before jetridge could report them).
#pragma once

#include "io_detail.hpp"

#include <OpenMesh/Core/IO/importer/BaseImporter.hh>

namespace jetridge::io_detail {

class SoupImporter final : public OpenMesh::IO::BaseImporter {
 public:
  explicit SoupImporter(PolygonSoup& soup) : soup_(soup) {}

  OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3f& p) override { return push_vertex(p[0], p[1], p[2]); }
  OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3d& p) override { return push_vertex(p[0], p[1], p[2]); }
  OpenMesh::VertexHandle add_vertex() override { return push_vertex(0, 0, 0); }
  void set_point(OpenMesh::VertexHandle v, const OpenMesh::Vec3f& p) override;
  void set_normal(OpenMesh::VertexHandle v, const OpenMesh::Vec3f& n) override { store_normal(v, n[0], n[1], n[2]); }
  void set_normal(OpenMesh::VertexHandle v, const OpenMesh::Vec3d& n) override { store_normal(v, n[0], n[1], n[2]); }
  OpenMesh::FaceHandle add_face(const VHandles& corners) override;

  std::size_t n_vertices() const override { return soup_.num_vertices(); }
  std::size_t n_faces() const override { return soup_.num_polygons(); }
  std::size_t n_edges() const override { return 0; }
  void reserve(unsigned int nv, unsigned int ne, unsigned int nf) override;

  // Halfedge-level input (only the OM format uses it) is not supported.
  OpenMesh::HalfedgeHandle add_edge(OpenMesh::VertexHandle, OpenMesh::VertexHandle) override { return OpenMesh::HalfedgeHandle(); }
  OpenMesh::FaceHandle add_face(OpenMesh::HalfedgeHandle) override { return OpenMesh::FaceHandle(); }
  void set_halfedge(OpenMesh::VertexHandle, OpenMesh::HalfedgeHandle) override {}
  void set_next(OpenMesh::HalfedgeHandle, OpenMesh::HalfedgeHandle) override {}
  void set_face(OpenMesh::HalfedgeHandle, OpenMesh::FaceHandle) override {}

  // Colours, texture coordinates, status bits and face normals are ignored.
  void add_face_texcoords(OpenMesh::FaceHandle, OpenMesh::VertexHandle, const std::vector<OpenMesh::Vec2f>&) override {}
  void add_face_texcoords(OpenMesh::FaceHandle, OpenMesh::VertexHandle, const std::vector<OpenMesh::Vec3f>&) override {}
  void set_face_texindex(OpenMesh::FaceHandle, int) override {}
  void request_face_texcoords2D() override {}
  void add_texture_information(int, std::string) override {}
  void set_texcoord(OpenMesh::VertexHandle, const OpenMesh::Vec2f&) override {}
  void set_texcoord(OpenMesh::VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_texcoord(OpenMesh::HalfedgeHandle, const OpenMesh::Vec2f&) override {}
  void set_texcoord(OpenMesh::HalfedgeHandle, const OpenMesh::Vec3f&) override {}
  void set_color(OpenMesh::VertexHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(OpenMesh::VertexHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(OpenMesh::VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_color(OpenMesh::VertexHandle, const OpenMesh::Vec4f&) override {}
  void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec3f&) override {}
  void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec4f&) override {}
  void set_color(OpenMesh::FaceHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(OpenMesh::FaceHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(OpenMesh::FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_color(OpenMesh::FaceHandle, const OpenMesh::Vec4f&) override {}
  void set_normal(OpenMesh::FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(OpenMesh::FaceHandle, const OpenMesh::Vec3d&) override {}
  void set_status(OpenMesh::VertexHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_status(OpenMesh::HalfedgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_status(OpenMesh::EdgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_status(OpenMesh::FaceHandle, const OpenMesh::Attributes::StatusInfo&) override {}

 private:
  OpenMesh::VertexHandle push_vertex(double x, double y, double z);
  void store_normal(OpenMesh::VertexHandle v, double x, double y, double z);
  bool valid(OpenMesh::VertexHandle v) const {
    return v.idx() >= 0 && static_cast<std::size_t>(v.idx()) < soup_.num_vertices();
  }
  PolygonSoup& soup_;
};

}  // namespace jetridge::io_detail
