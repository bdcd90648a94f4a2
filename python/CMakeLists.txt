# The Python package: jetridge/ (pure Python: arguments, docstrings, result classes) over
# _jetridge (pybind11). Built into ${CMAKE_BINARY_DIR}/python/jetridge, usable from there:
#   PYTHONPATH=build/python /usr/bin/python3 -c "import jetridge"
# setup.py builds the same target for `pip install`.
set(JETRIDGE_PY_DIR ${CMAKE_BINARY_DIR}/python/jetridge)
pybind11_add_module(_jetridge src/module.cpp src/arrays.cpp src/mesh_module.cpp src/polysurf_module.cpp)
target_link_libraries(_jetridge PRIVATE jetridge)
target_include_directories(_jetridge PRIVATE ${FLINT_INCLUDE_DIR})
target_compile_definitions(_jetridge PRIVATE JETRIDGE_VERSION="${PROJECT_VERSION}")
set_target_properties(_jetridge PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${JETRIDGE_PY_DIR})

# The pure-Python files beside the extension, copied on every build when changed.
file(GLOB JETRIDGE_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/jetridge/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/jetridge/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/jetridge/py.typed)
set(copied "")
foreach(f ${JETRIDGE_PY_FILES})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${JETRIDGE_PY_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${JETRIDGE_PY_DIR}/${name}
    DEPENDS ${f} VERBATIM)
  list(APPEND copied ${JETRIDGE_PY_DIR}/${name})
endforeach()
add_custom_target(jetridge_python_files ALL DEPENDS ${copied})
add_dependencies(_jetridge jetridge_python_files)
