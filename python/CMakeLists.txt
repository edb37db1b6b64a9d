# The Python module `dexcube` (docs/python.md): dexcube/_core, a pybind11
# extension over the scenario loader and the tasks, and the pure Python
# package around it, laid out in build/python so that
# `PYTHONPATH=build/python /usr/bin/python3 -c "import dexcube"` works from
# the build tree. NO_EXTRAS: no LTO and no strip, the flags of the rest.
pybind11_add_module(dexcube_python MODULE NO_EXTRAS
  src/module.cpp
  # One process: MPI is the command's (mpirun), never a Python process's.
  ${PROJECT_SOURCE_DIR}/scenarios/src/tasks/mpi_session_none.cpp
)
set_target_properties(dexcube_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/dexcube)
target_link_libraries(dexcube_python PRIVATE dexcube::tasks dexcube::scenarios TBB::tbb dexcube_warnings)

set(DEXCUBE_PYTHON_FILES dexcube/__init__.py dexcube/__init__.pyi dexcube/py.typed)
foreach(f ${DEXCUBE_PYTHON_FILES})
  configure_file(${f} ${PROJECT_BINARY_DIR}/python/${f} COPYONLY)
endforeach()

# Into the prefix's dist-packages for this Python (on Debian's sys.path for
# /usr and /usr/local alike).
set(DEXCUBE_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where `cmake --install` puts the dexcube package, relative to the prefix")
install(TARGETS dexcube_python LIBRARY DESTINATION ${DEXCUBE_PYTHON_INSTALL_DIR}/dexcube)
install(FILES ${DEXCUBE_PYTHON_FILES} DESTINATION ${DEXCUBE_PYTHON_INSTALL_DIR}/dexcube)

if(BUILD_TESTING)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/python ${PROJECT_BINARY_DIR}/tests/python)
endif()
