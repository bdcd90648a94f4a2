// write_file_atomic: any text or bytes, through the same temporary-and-rename path as the other writers.
#include <jetridge/io.hpp>

#include "atomic_file.hpp"

namespace jetridge {

void write_file_atomic(const std::string& path, std::string_view bytes) {
  io_detail::AtomicFile file(path);
  constexpr std::size_t chunk = 1 << 20;
  for (std::size_t i = 0; i < bytes.size(); i += chunk) file.write(bytes.substr(i, chunk));
  file.commit();
}

}  // namespace jetridge
