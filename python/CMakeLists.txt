# The Python module `spindle`: a compiled extension (spindle._spindle) and the pure-Python parts
# (the analysis report). Both are assembled in ${CMAKE_BINARY_DIR}/python, so that
# PYTHONPATH=<build>/python makes `import spindle` work without installing anything.

# Debian's interpreter: numpy, matplotlib and pytest come from Debian packages, which a pyenv or
# virtualenv interpreter earlier on PATH would not see.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

set(SPINDLE_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "where the spindle Python package is assembled")
set(SPINDLE_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "the interpreter that runs the Python parts")

# NO_EXTRAS: no link-time optimisation, which made the link take minutes on 2 cores for no gain
# measurable at the Python call overhead.
pybind11_add_module(spindle_python MODULE NO_EXTRAS src/module.cpp src/bind_tree.cpp src/bind_hybrid.cpp)
target_link_libraries(spindle_python PRIVATE spindle)
set_target_properties(spindle_python PROPERTIES OUTPUT_NAME _spindle
                      LIBRARY_OUTPUT_DIRECTORY ${SPINDLE_PYTHON_DIR}/spindle)

file(GLOB SPINDLE_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/spindle/*.py)
set(copied)
foreach(src ${SPINDLE_PY_SOURCES})
  get_filename_component(name ${src} NAME)
  set(dst ${SPINDLE_PYTHON_DIR}/spindle/${name})
  add_custom_command(OUTPUT ${dst} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${dst} DEPENDS ${src})
  list(APPEND copied ${dst})
endforeach()
add_custom_target(spindle_python_package ALL DEPENDS ${copied})
add_dependencies(spindle_python spindle_python_package)

if(SPINDLE_BUILD_TESTS)
  add_test(NAME python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${SPINDLE_PYTHON_DIR};SPINDLE_MODELS_DIR=${PROJECT_SOURCE_DIR}/models;SPINDLE_CLI=$<TARGET_FILE:spindle_cli>")
endif()
