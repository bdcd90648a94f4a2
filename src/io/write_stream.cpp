// Writers that stream: a binary PLY mesh vertex by vertex, the quantities CSV part by part.
#include <jetridge/io.hpp>

#include "atomic_file.hpp"
#include "little_endian.hpp"
#include "number_text.hpp"
#include "quantity_row.hpp"

#include <bit>
#include <cstring>
#include <stdexcept>

namespace jetridge {

using io_detail::append_le;

struct PlyMeshStream::Impl {
  io_detail::ChunkedWriter out;
  std::size_t vertices, faces, vertices_written = 0, faces_written = 0;
  Impl(const std::string& path, std::size_t v, std::size_t f) : out(path), vertices(v), faces(f) {}
};

PlyMeshStream::PlyMeshStream(const std::string& path, std::size_t vertices, std::size_t faces)
    : impl_(std::make_unique<Impl>(path, vertices, faces)) {
  std::string& b = impl_->out.buffer();
  b += "ply\nformat binary_little_endian 1.0\ncomment jetridge\nelement vertex " + std::to_string(vertices) +
       "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(faces) +
       "\nproperty list uchar int vertex_indices\nend_header\n";
}

PlyMeshStream::~PlyMeshStream() = default;

void PlyMeshStream::vertex(const double* xyz) {
  if (impl_->faces_written > 0 || impl_->vertices_written == impl_->vertices)
    throw std::logic_error("PlyMeshStream: vertex out of place");
  std::string& b = impl_->out.buffer();
  for (int k = 0; k < 3; ++k) append_le(b, static_cast<float>(xyz[k]));
  ++impl_->vertices_written;
  impl_->out.maybe_flush();
}

void PlyMeshStream::face(const index_t* abc) {
  if (impl_->vertices_written != impl_->vertices || impl_->faces_written == impl_->faces)
    throw std::logic_error("PlyMeshStream: face out of place");
  std::string& b = impl_->out.buffer();
  b += static_cast<char>(3);
  for (int k = 0; k < 3; ++k) {
    if (abc[k] < 0 || static_cast<std::size_t>(abc[k]) >= impl_->vertices)
      throw std::invalid_argument("PlyMeshStream: vertex index " + std::to_string(abc[k]) + " out of range");
    append_le(b, static_cast<std::int32_t>(abc[k]));
  }
  ++impl_->faces_written;
  impl_->out.maybe_flush();
}

void PlyMeshStream::commit() {
  if (impl_->vertices_written != impl_->vertices || impl_->faces_written != impl_->faces)
    throw std::logic_error("PlyMeshStream: fewer vertices or faces than announced");
  impl_->out.commit();
}

struct QuantityCsvStream::Impl {
  io_detail::ChunkedWriter out;
  explicit Impl(const std::string& path) : out(path) {}
};

QuantityCsvStream::QuantityCsvStream(const std::string& path) : impl_(std::make_unique<Impl>(path)) {
  std::string& b = impl_->out.buffer();
  for (const char* name : quantity_columns()) {
    if (b.size()) b += ',';
    b += name;
  }
  b += '\n';
}

QuantityCsvStream::~QuantityCsvStream() = default;

void QuantityCsvStream::append(std::span<const double> positions, std::span<const MongeForm> quantities) {
  io_detail::check_quantity_sizes(positions, quantities.size());
  std::string& b = impl_->out.buffer();
  for (std::size_t v = 0; v < quantities.size(); ++v) {
    for (double x : io_detail::quantity_row(&positions[3 * v], quantities[v])) {
      io_detail::append_number(b, x);
      b += ',';
    }
    io_detail::append_integer(b, quantities[v].flags);
    b += '\n';
    impl_->out.maybe_flush();
  }
}

void QuantityCsvStream::commit() { impl_->out.commit(); }

}  // namespace jetridge
