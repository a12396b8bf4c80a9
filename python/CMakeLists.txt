# The Python module (pybind11, Debian's pybind11-dev): `import gsdem` in python3 and in pvpython,
# which then share ParaView's VTK libraries with gsdem's output stage. Built into
# build/python/gsdem (PYTHONPATH=build/python), installed into PREFIX/lib/python3/dist-packages.
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "pybind11 not found (scripts/setup.sh installs pybind11-dev): no Python module")
  return()
endif()
set(gsdem_python_dir ${CMAKE_BINARY_DIR}/python/gsdem)
pybind11_add_module(gsdem_python NO_EXTRAS gsdem_module.cpp)  # NO_EXTRAS: no LTO (a slow link)
set_target_properties(gsdem_python PROPERTIES OUTPUT_NAME _gsdem LIBRARY_OUTPUT_DIRECTORY ${gsdem_python_dir}
  INSTALL_RPATH "$ORIGIN/../../..")
target_link_libraries(gsdem_python PRIVATE gsdem::io gsdem_study)
target_compile_options(gsdem_python PRIVATE -Wall -Wextra)
# The package's Python files beside the module, in the build tree as once installed.
configure_file(gsdem/__init__.py ${gsdem_python_dir}/__init__.py COPYONLY)
install(TARGETS gsdem_python LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/gsdem)
install(FILES gsdem/__init__.py DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages/gsdem)
