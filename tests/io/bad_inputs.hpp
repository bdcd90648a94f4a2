// Malformed input files, shared by the reader tests (test_io) and the CLI
// tests (test_cli): each names the file to create and a word its error
// message must contain.
#pragma once

#include <cstdint>
#include <cstring>
#include <limits>
#include <ostream>
#include <random>
#include <string>
#include <vector>

namespace jetridge::testing {

struct BadInput {
  std::string name;      // test name
  std::string filename;  // created in a temp dir
  enum Kind { file, missing, directory } kind = file;
  std::string bytes;     // content when kind == file
  std::string word;      // the message must contain it ("" = any message)
};

// GoogleTest prints a parameter with this instead of its raw bytes.
inline void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name; }

template <class T>
std::string le_bytes(T v) {
  std::string s(sizeof(T), '\0');
  std::memcpy(s.data(), &v, sizeof(T));  // tests run on little-endian machines
  return s;
}

inline std::string random_bytes(std::size_t n, unsigned seed) {
  std::mt19937 gen(seed);
  std::string s(n, '\0');
  for (char& c : s) c = static_cast<char>(gen() & 0xff);
  return s;
}

inline std::string ply_ascii_header(int vertices, int faces) {
  std::string h = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(vertices) +
                  "\nproperty float x\nproperty float y\nproperty float z\n";
  if (faces >= 0) h += "element face " + std::to_string(faces) + "\nproperty list uchar int vertex_indices\n";
  return h + "end_header\n";
}

inline std::string ply_binary_header(int vertices, int faces) {
  std::string h = ply_ascii_header(vertices, faces);
  return h.replace(h.find("ascii"), 5, "binary_little_endian");
}

inline std::string ply_binary_vertex(float x, float y, float z) { return le_bytes(x) + le_bytes(y) + le_bytes(z); }
inline std::string ply_binary_triangle(int a, int b, int c) {
  return std::string(1, '\3') + le_bytes<std::int32_t>(a) + le_bytes<std::int32_t>(b) + le_bytes<std::int32_t>(c);
}

inline std::string binary_stl(const std::vector<std::vector<float>>& facets, std::uint32_t announced) {
  std::string s(80, '\0');
  s += le_bytes(announced);
  for (const auto& f : facets) {  // 9 corner coordinates; the normal is zero
    for (int k = 0; k < 3; ++k) s += le_bytes(0.0f);
    for (float x : f) s += le_bytes(x);
    s += std::string(2, '\0');
  }
  return s;
}

// A PLY header whose format line has the given version, for 3 vertices.
inline std::string ply_version(const std::string& version, const std::string& kind = "ascii") {
  return "ply\nformat " + kind + " " + version +
         "\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
}

// A strip of `faces` triangles whose last face has the index 2^31.
inline std::string obj_strip_with_huge_index(int faces) {
  std::string s;
  for (int i = 0; i < faces / 2 + 1; ++i) s += "v " + std::to_string(i) + " 0 0\nv " + std::to_string(i) + " 1 0\n";
  for (int f = 0; f < faces; ++f) {
    const int a = 2 * (f / 2) + 1;  // 1-based: bottom a, top a + 1, next bottom a + 2, next top a + 3
    s += f % 2 == 0 ? "f " + std::to_string(a) + " " + std::to_string(a + 2) + " " + std::to_string(a + 1) + "\n"
                    : "f " + std::to_string(a + 1) + " " + std::to_string(a + 2) + " " +
                          (f == faces - 1 ? std::string("2147483648") : std::to_string(a + 3)) + "\n";
  }
  return s;
}

inline const std::string one_triangle_off = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

inline std::vector<BadInput> bad_inputs() {
  const std::string tri = "0 0 0\n1 0 0\n0 1 0\n";
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  std::string short_off = "OFF\n100 1 0\n";
  for (int i = 0; i < 10; ++i) short_off += std::to_string(i) + " 0 0\n";
  short_off += "3 0 1 2\n";
  std::vector<BadInput> v = {
      {"Missing", "missing.off", BadInput::missing, "", "no such file"},
      {"Directory", "folder.off", BadInput::directory, "", "directory"},
      {"Empty", "empty.off", BadInput::file, "", "empty"},
      {"UnknownExtension", "mesh.foo", BadInput::file, one_triangle_off, "extension"},
      {"NoExtension", "mesh", BadInput::file, one_triangle_off, "extension"},
      // Malformed headers.
      {"OffGarbageCounts", "counts.off", BadInput::file, "OFF\nabc def ghi\n" + tri, "header"},
      {"OffTwoCounts", "two.off", BadInput::file, "OFF\n3 1\n" + tri + "3 0 1 2\n", "header"},
      {"OffNegativeCount", "neg.off", BadInput::file, "OFF\n-3 1 0\n" + tri + "3 0 1 2\n", "header"},
      {"OffBadMagic", "magic.off", BadInput::file, "OFX\n3 1 0\n" + tri + "3 0 1 2\n", "header"},
      {"OffBinary", "bin.off", BadInput::file, "OFF BINARY\n" + std::string(12, '\0'), "binary"},
      {"PlyBrokenKeyword", "kw.ply", BadInput::file,
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_heder\n" + tri, "header"},
      {"PlyBadCount", "count.ply", BadInput::file,
       "ply\nformat ascii 1.0\nelement vertex abc\nproperty float x\nproperty float y\nproperty float z\nend_header\n" + tri, "header"},
      {"PlyNoEndHeader", "noend.ply", BadInput::file,
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n", "header"},
      {"PlyCommentBeforeFormat", "cfmt.ply", BadInput::file, "ply\ncomment c\nformat ascii 1.0\nend_header\n", "header"},
      {"PlyEmptyHugeElement", "huge.ply", BadInput::file,
       "ply\nformat ascii 1.0\nelement junk 1000000000000000000\n" + ply_ascii_header(3, -1).substr(20) + tri, "header"},
      {"PlyNotPly", "notply.ply", BadInput::file, "plx\nformat ascii 1.0\n", "header"},
      // Versions OpenMesh's PLY reader loops forever on.
      {"PlyVersionWord", "vword.ply", BadInput::file, ply_version("x") + tri, "version"},
      {"PlyVersionOverflow", "vhuge.ply", BadInput::file, ply_version("1e999") + tri, "version"},
      {"PlyVersionSlash", "vslash.ply", BadInput::file, ply_version("/1.0") + tri, "version"},
      {"PlyVersionNul", "vnul.ply", BadInput::file, ply_version(std::string("1\0.0", 4)) + tri, "version"},
      {"PlyVersionBinaryWord", "vbin.ply", BadInput::file,
       ply_version("one", "binary_little_endian") + std::string(36, '\0'), "version"},
      {"PlyUnknownType", "type.ply", BadInput::file,
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float128 x\nend_header\n" + tri, "header"},
      // Face properties besides the index list: OpenMesh's reader takes a scalar before it for the
      // list's length, and loops without end, growing, on a float after it (in binary, on any).
      {"PlyFaceFloatAfterIndices", "ffloat.ply", BadInput::file,
       ply_ascii_header(3, 1).insert(ply_ascii_header(3, 1).size() - 11, "property float quality\n") + tri + "3 0 1 2 0.5\n",
       "'quality' is not supported"},
      {"PlyFaceScalarBeforeIndices", "fred.ply", BadInput::file,
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
       "property uchar red\nproperty list uchar int vertex_indices\nend_header\n" + tri + "7 3 0 1 2\n",
       "'red' is not supported"},
      {"PlyBinaryFaceByteAfterIndices", "fbyte.ply", BadInput::file,
       ply_binary_header(3, 1).insert(ply_binary_header(3, 1).size() - 11, "property uchar red\n") +
           ply_binary_vertex(0, 0, 0) + ply_binary_vertex(1, 0, 0) + ply_binary_vertex(0, 1, 0) +
           ply_binary_triangle(0, 1, 2) + std::string(1, '\7'),
       "'red' is not supported"},
      {"PlyNoXyz", "noxyz.ply", BadInput::file,
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nend_header\n0 0\n1 0\n0 1\n", "x, y or z"},
      // Fewer elements than the header promises.
      {"PlyTruncatedBinaryVertices", "trunc.ply", BadInput::file, ply_binary_header(100, -1) + std::string(120, '\0'), "truncated"},
      {"PlyTruncatedBinaryFaces", "truncf.ply", BadInput::file,
       ply_binary_header(3, 2) + ply_binary_vertex(0, 0, 0) + ply_binary_vertex(1, 0, 0) + ply_binary_vertex(0, 1, 0) +
           ply_binary_triangle(0, 1, 2) + std::string(1, '\3') + le_bytes<std::int32_t>(0),
       "truncated"},
      {"OffFewerVertices", "short.off", BadInput::file, short_off, "promises"},
      {"OffFewerFaces", "shortf.off", BadInput::file, "OFF\n3 2 0\n" + tri + "3 0 1 2\n", "promises"},
      {"PlyAsciiFewerVertices", "short.ply", BadInput::file, ply_ascii_header(100, 1) + tri + "3 0 1 2\n", "promises"},
      {"OffTruncatedFaceLine", "truncface.off", BadInput::file, "OFF\n3 1 0\n" + tri + "3 0 1\n", "corners"},
      {"OffTwoCornerFace", "twocorner.off", BadInput::file, "OFF\n3 2 0\n" + tri + "3 0 1 2\n2 0 1\n", "corners"},
      {"StlTruncatedBinary", "trunc.stl", BadInput::file, binary_stl({{0, 0, 0, 1, 0, 0, 0, 1, 0}}, 1000), "truncated"},
      {"StlTruncatedAscii", "trunc_ascii.stl", BadInput::file,
       "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n", "truncated"},
      // Non-finite coordinates.
      {"OffNan", "nan.off", BadInput::file, "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n", "non-finite"},
      {"OffInf", "inf.off", BadInput::file, "OFF\n3 1 0\n0 0 0\n1 -inf 0\n0 1 0\n3 0 1 2\n", "non-finite"},
      {"OffDoubleOverflow", "big.off", BadInput::file, "OFF\n3 1 0\n0 0 0\n1e400 0 0\n0 1 0\n3 0 1 2\n", "non-finite"},
      {"OffWord", "word.off", BadInput::file, "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n", "not a number"},
      {"PlyAsciiNan", "nan.ply", BadInput::file, ply_ascii_header(3, 1) + "0 0 0\nNaN 0 0\n0 1 0\n3 0 1 2\n", "non-finite"},
      {"PlyBinaryNan", "nanbin.ply", BadInput::file,
       ply_binary_header(3, 1) + ply_binary_vertex(0, 0, 0) + ply_binary_vertex(1, nan, 0) + ply_binary_vertex(0, 1, 0) +
           ply_binary_triangle(0, 1, 2),
       "non-finite"},
      {"ObjNan", "nan.obj", BadInput::file, "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "non-finite"},
      {"StlAsciiNan", "nan.stl", BadInput::file,
       "solid s\nfacet normal 0 0 1\nouter loop\nvertex nan 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid s\n",
       "non-finite"},
      {"StlBinaryInf", "inf.stl", BadInput::file, binary_stl({{0, 0, 0, inf, 0, 0, 0, 1, 0}}, 1), "non-finite"},
      {"XyzNan", "nan.xyz", BadInput::file, "0 0 0\n1 nan 0\n", "non-finite"},
      // OpenMesh reads the body's first values as the vertices whatever element comes first.
      {"PlyElementBeforeVertex", "first.ply", BadInput::file,
       "ply\nformat ascii 1.0\nelement junk 2\nproperty list uchar int v\n" + ply_ascii_header(3, 1).substr(21) +
           "0\n1 7\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       "before the 'vertex'"},
      {"PlyVertexTwice", "twice.ply", BadInput::file,
       "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n" +
           ply_ascii_header(3, 1).substr(21) + "0 0 0\n1 0 0\n0 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       "twice"},
      // Cut between two facets: every facet read is whole, the rest of the mesh is missing.
      {"StlAsciiNoEndsolid", "cut.stl", BadInput::file,
       "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n",
       "endsolid"},
      {"StlAsciiCutAfterCorners", "cut2.stl", BadInput::file,
       "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nend", "endsolid"},
      // Read in single precision, a model at 1e-300 would become one point at the origin.
      {"ObjTinyModel", "tiny.obj", BadInput::file, "v 0 0 0\nv 1e-300 0 0\nv 0 2e-300 0\nf 1 2 3\n", "2^-100"},
      {"ObjBelowDoubleModel", "tiny2.obj", BadInput::file, "v 0 0 0\nv 1e-400 0 0\nv 0 1e-400 0\nf 1 2 3\n", "2^-100"},
      {"PlyAsciiTinyModel", "tiny.ply", BadInput::file, ply_ascii_header(3, 1) + "0 0 0\n1e-300 0 0\n0 1e-35 0\n3 0 1 2\n", "2^-100"},
      {"StlAsciiTinyModel", "tiny.stl", BadInput::file,
       "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1e-300 0 0\nvertex 0 1e-300 0\nendloop\nendfacet\nendsolid t\n",
       "2^-100"},
      // Face indices out of range.
      {"OffIndexTooLarge", "oor.off", BadInput::file, "OFF\n3 1 0\n" + tri + "3 0 1 5\n", "out of range"},
      {"OffIndexNegative", "negidx.off", BadInput::file, "OFF\n3 1 0\n" + tri + "3 0 -1 2\n", "out of range"},
      {"ObjIndexTooLarge", "oor.obj", BadInput::file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "out of range"},
      {"ObjIndexZero", "zero.obj", BadInput::file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "out of range"},
      {"ObjIndexNegative", "negidx.obj", BadInput::file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -9\n", "out of range"},
      // OpenMesh drops a face with an index of 2^31 or more (the file then read as a cloud).
      {"ObjIndex2Pow31", "big.obj", BadInput::file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2147483648\n", "out of range"},
      {"ObjIndex2Pow32Plus3", "big3.obj", BadInput::file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4294967299\n",
       "out of range"},
      {"ObjIndexHugeAmongMany", "bigmany.obj", BadInput::file, obj_strip_with_huge_index(800), "out of range"},
      {"PlyAsciiIndexNegative", "negidx.ply", BadInput::file, ply_ascii_header(3, 1) + tri + "3 0 -2 1\n", "out of range"},
      {"PlyBinaryIndexTooLarge", "oor.ply", BadInput::file,
       ply_binary_header(3, 1) + ply_binary_vertex(0, 0, 0) + ply_binary_vertex(1, 0, 0) + ply_binary_vertex(0, 1, 0) +
           ply_binary_triangle(0, 1, 3),
       "out of range"},
      // Topology refused unless lenient.
      {"OffNonManifoldEdge", "nonmanifold.off", BadInput::file,
       "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n", "non-manifold"},
      {"OffIsolatedVertex", "isolated.off", BadInput::file, "OFF\n4 1 0\n" + tri + "5 5 5\n3 0 1 2\n", "isolated"},
      // Nothing to read.
      {"OffZeroVertices", "zero.off", BadInput::file, "OFF\n0 0 0\n", "no vertices"},
      {"PlyZeroVertices", "zero.ply", BadInput::file, ply_ascii_header(0, 0), "no vertices"},
      {"ObjZeroVertices", "zero.obj", BadInput::file, "# only a comment\n", "no vertices"},
      {"StlZeroFacets", "zero.stl", BadInput::file, "solid s\nendsolid s\n", "no vertices"},
      {"XyzZeroPoints", "zero.xyz", BadInput::file, "# nothing\n\n", "no points"},
      {"XyzFourColumns", "four.xyz", BadInput::file, "0 0 0 1\n", "expected 3 or 6"},
      {"XyzMixedColumns", "mixed.xyz", BadInput::file, "0 0 0\n1 0 0 0 0 1\n", "first point"},
  };
  // Random bytes in every format must give a message, never a crash or a hang.
  unsigned seed = 1;
  for (const char* ext : {"off", "ply", "obj", "stl", "xyz"}) {
    v.push_back({std::string("RandomBytes_") + ext, std::string("random.") + ext, BadInput::file, random_bytes(4096, seed++), ""});
    v.push_back({std::string("RandomAfterHeader_") + ext, std::string("rheader.") + ext, BadInput::file,
                 std::string(ext == std::string("ply") ? "ply\nformat binary_little_endian 1.0\nelement vertex 50\n"
                                                         "property float x\nproperty float y\nproperty float z\nend_header\n"
                                                       : ext == std::string("off") ? "OFF\n50 10 0\n" : "solid \n") +
                     random_bytes(300, seed++),
                 ""});
  }
  return v;
}

}  // namespace jetridge::testing
