# The Python module's tests (pytest, python3-pytest), one CTest case per
# file so that `ctest -j2` runs them side by side. They import dexcube from
# build/python and compare with the dexcube command's JSON.
set(DEXCUBE_PYTEST_FILES
  test_load.py
  test_tasks.py
  test_eval.py
  test_interrupt.py
  test_docs.py
)
foreach(f ${DEXCUBE_PYTEST_FILES})
  get_filename_component(name ${f} NAME_WE)
  add_test(NAME python/${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${f}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python/${name} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;DEXCUBE_EXE=$<TARGET_FILE:dexcube>;MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 300)
endforeach()
