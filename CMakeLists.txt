cmake_minimum_required(VERSION 3.25)
project(jetridge VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(JETRIDGE_BUILD_TESTS "Build the test suite" ON)
option(JETRIDGE_BUILD_BENCH "Build the benchmarks (needs CGAL headers)" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(OpenMesh REQUIRED)
find_package(nanoflann REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PNG REQUIRED)
find_package(fmt REQUIRED)  # header-only: Dragonbox's shortest digits for the text writers

# Release flags. The project builds where it runs (setup script, CI), so by
# default it uses the build machine's vector width; turn off for portable binaries.
option(JETRIDGE_NATIVE "Optimize for the build machine's CPU (-march=native)" ON)
set(JETRIDGE_OPT_FLAGS -O3 -fno-math-errno)
if(JETRIDGE_NATIVE)
  list(APPEND JETRIDGE_OPT_FLAGS -march=native)
endif()
# GCC 12 reports a false -Wmaybe-uninitialized inside its own AVX-512 intrinsics (via Eigen).
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-maybe-uninitialized "$<$<CONFIG:Release>:${JETRIDGE_OPT_FLAGS}>")

# The sanitizer build (scripts/sanitize.sh, -DCMAKE_BUILD_TYPE=Sanitize): ASan + UBSan, LeakSanitizer
# with ASan. -O1 and line tables only (-g1): the stacks name file and line, and a cold build stays short.
set(JETRIDGE_SANITIZE_FLAGS "-O1 -g1 -fno-omit-frame-pointer -fsanitize=address,undefined")
set(CMAKE_CXX_FLAGS_SANITIZE "${JETRIDGE_SANITIZE_FLAGS}" CACHE STRING "C++ flags of the Sanitize build type")
set(CMAKE_EXE_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined" CACHE STRING "Linker flags of the Sanitize build type")
set(CMAKE_SHARED_LINKER_FLAGS_SANITIZE "-fsanitize=address,undefined" CACHE STRING "Linker flags of the Sanitize build type")

# One static library, built layer by layer; each layer is a folder of src/.
# Layers (see docs/architecture.md): mesh -> jets -> surfaces/io -> study.
file(GLOB JETRIDGE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/src/mesh/*.cpp
  ${CMAKE_SOURCE_DIR}/src/jets/*.cpp
  ${CMAKE_SOURCE_DIR}/src/io/*.cpp
  ${CMAKE_SOURCE_DIR}/src/surfaces/*.cpp
  ${CMAKE_SOURCE_DIR}/src/study/*.cpp
  ${CMAKE_SOURCE_DIR}/src/ridges/*.cpp
  ${CMAKE_SOURCE_DIR}/src/polysurf/*.cpp
  ${CMAKE_SOURCE_DIR}/src/topology/*.cpp
  ${CMAKE_SOURCE_DIR}/src/render/*.cpp
  ${CMAKE_SOURCE_DIR}/src/reconstruct/*.cpp)
# CGAL's Surface_mesher meshes the blend of two ellipsoids (`jetridge generate blend`):
# the library's only CGAL code, one translation unit with CGAL's flags (-frounding-math)
# kept to itself; it links GMP/MPFR. Without CGAL that generator throws.
list(FILTER JETRIDGE_SOURCES EXCLUDE REGEX "/src/surfaces/blend_mesher\\.cpp$")
add_library(jetridge_blend_mesher OBJECT ${CMAKE_SOURCE_DIR}/src/surfaces/blend_mesher.cpp)
target_include_directories(jetridge_blend_mesher PRIVATE ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src)
find_package(CGAL QUIET)
if(CGAL_FOUND)
  target_link_libraries(jetridge_blend_mesher PRIVATE CGAL::CGAL)
  target_compile_definitions(jetridge_blend_mesher PRIVATE JETRIDGE_HAVE_CGAL)
else()
  message(WARNING "CGAL not found: 'jetridge generate blend' will be unavailable")
endif()
# CGAL's advancing-front surface reconstruction gives point clouds a surface for
# the ridges (src/reconstruct/): likewise one translation unit with CGAL's flags.
list(FILTER JETRIDGE_SOURCES EXCLUDE REGEX "/src/reconstruct/advancing_front\\.cpp$")
add_library(jetridge_advancing_front OBJECT ${CMAKE_SOURCE_DIR}/src/reconstruct/advancing_front.cpp)
target_include_directories(jetridge_advancing_front PRIVATE ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src)
if(CGAL_FOUND)
  target_link_libraries(jetridge_advancing_front PRIVATE CGAL::CGAL)
  target_compile_definitions(jetridge_advancing_front PRIVATE JETRIDGE_HAVE_CGAL)
endif()
add_library(jetridge STATIC ${JETRIDGE_SOURCES})
target_include_directories(jetridge PUBLIC ${CMAKE_SOURCE_DIR}/include PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(jetridge
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE OpenMeshCore nanoflann::nanoflann nlohmann_json::nlohmann_json PNG::PNG fmt::fmt-header-only
          jetridge_blend_mesher jetridge_advancing_front)

# Exact arithmetic of the polysurf layer (Debian: libflint-dev, libflint-arb-dev, libgmp-dev;
# no pkg-config files, so found by name). FLINT is public: polysurf's headers expose fmpz_mpoly.
find_path(FLINT_INCLUDE_DIR flint/fmpz_mpoly.h REQUIRED)
find_library(FLINT_LIBRARY flint REQUIRED)
find_path(ARB_INCLUDE_DIR arb.h PATH_SUFFIXES arb flint-arb REQUIRED)
find_library(ARB_LIBRARY NAMES flint-arb arb REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
target_include_directories(jetridge PUBLIC ${FLINT_INCLUDE_DIR} PRIVATE ${ARB_INCLUDE_DIR})
target_link_libraries(jetridge PUBLIC ${FLINT_LIBRARY} ${GMP_LIBRARY} PRIVATE ${ARB_LIBRARY})
# The HTML viewer (src/view/, its browser script bundled from viewer/).
add_subdirectory(src/view)

file(GLOB JETRIDGE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/*.cpp)
add_executable(jetridge_cli ${JETRIDGE_APP_SOURCES})
set_target_properties(jetridge_cli PROPERTIES OUTPUT_NAME jetridge RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_include_directories(jetridge_cli PRIVATE ${CMAKE_SOURCE_DIR}/apps)
target_link_libraries(jetridge_cli PRIVATE jetridge CLI11::CLI11 nlohmann_json::nlohmann_json)

if(JETRIDGE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(JETRIDGE_BUILD_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# The Python package (python/, pybind11 from Debian: python3-pybind11), for Debian's
# /usr/bin/python3 unless Python_EXECUTABLE says otherwise (setup.py passes its own).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
option(JETRIDGE_BUILD_PYTHON "Build the Python package (needs pybind11 and Python's headers)" ${pybind11_FOUND})
if(JETRIDGE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
