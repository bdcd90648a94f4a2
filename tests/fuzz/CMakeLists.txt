# libFuzzer harnesses for the readers and the surface parser, built with clang on their own
# (scripts/fuzz.sh): the sources they exercise are compiled here with coverage and the sanitizers.
cmake_minimum_required(VERSION 3.25)
project(jetridge_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

find_package(OpenMesh REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_path(FLINT_INCLUDE_DIR flint/fmpz_mpoly.h REQUIRED)
find_library(FLINT_LIBRARY flint REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)

# ASan + UBSan by default; the long runs may use UBSan alone (about twice the executions per second).
set(FUZZ_SANITIZERS "address,undefined" CACHE STRING "sanitizers of the harnesses (-fsanitize=)")
set(SANITIZE -fsanitize=${FUZZ_SANITIZERS} -fno-sanitize-recover=undefined -g -O1)
add_library(fuzz_targets STATIC
  ${ROOT}/src/io/build_sample.cpp ${ROOT}/src/io/check_obj_stl.cpp ${ROOT}/src/io/check_ply.cpp
  ${ROOT}/src/io/openmesh_read.cpp ${ROOT}/src/io/read_off.cpp ${ROOT}/src/io/read_surface.cpp
  ${ROOT}/src/io/soup_importer.cpp ${ROOT}/src/io/text_scan.cpp ${ROOT}/src/io/xyz.cpp
  ${ROOT}/src/mesh/adjacency.cpp ${ROOT}/src/mesh/edges.cpp
  ${ROOT}/src/polysurf/parse.cpp ${ROOT}/src/polysurf/poly.cpp)
target_include_directories(fuzz_targets PUBLIC ${ROOT}/include ${ROOT}/src ${FLINT_INCLUDE_DIR})
target_compile_options(fuzz_targets PUBLIC ${SANITIZE} -fsanitize=fuzzer-no-link)
# The OpenMP runtime calls of the mesh layer (pragmas are ignored without -fopenmp).
target_link_libraries(fuzz_targets PUBLIC gomp OpenMeshCore Eigen3::Eigen fmt::fmt-header-only ${FLINT_LIBRARY} ${GMP_LIBRARY})

foreach(format off obj ply stl xyz)
  add_executable(fuzz_read_${format} fuzz_read.cpp)
  target_compile_definitions(fuzz_read_${format} PRIVATE FUZZ_EXTENSION="${format}")
  target_link_libraries(fuzz_read_${format} PRIVATE fuzz_targets)
  target_link_options(fuzz_read_${format} PRIVATE ${SANITIZE} -fsanitize=fuzzer)
endforeach()
add_executable(fuzz_surface fuzz_surface.cpp)
target_link_libraries(fuzz_surface PRIVATE fuzz_targets)
target_link_options(fuzz_surface PRIVATE ${SANITIZE} -fsanitize=fuzzer)
