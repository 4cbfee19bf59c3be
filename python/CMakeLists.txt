# python: the `overtake` Python module (pybind11), built from the same libraries as the CLI.
# `import overtake` finds it in <build>/python (the README's PYTHONPATH), or where
# `cmake --install` puts it (Python's site-packages under the install prefix).
overtake_module(python
  SOURCES
    src/convert.cpp
  DEPENDS base io rom rom_io runtime vehicle_io verify
  LIBRARIES pybind11::headers Python3::Module)

pybind11_add_module(overtake_python_module MODULE src/module.cpp)
target_link_libraries(overtake_python_module PRIVATE overtake_python)
set_target_properties(overtake_python_module PROPERTIES OUTPUT_NAME overtake LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
overtake_warnings(overtake_python_module)
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib', vars={'base': '', 'platbase': ''}).lstrip('/'))"
                OUTPUT_VARIABLE OVERTAKE_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
install(TARGETS overtake_python_module LIBRARY DESTINATION ${OVERTAKE_PYTHON_SITE})
