# python/: the Python module `s2t` (pybind11), built into ${PROJECT_BINARY_DIR}/python
# so the tests import it from the build tree, and installed to
# <prefix>/${S2T_PYTHON_INSTALL_DIR}. It may use every module; no module uses it.
# It links the project's static libraries (built position-independent), so the
# one .so holds all of them and needs only the system's shared libraries.
set(S2T_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
  "where the s2t Python module is installed, relative to the prefix")

# NO_EXTRAS: no link-time optimisation (minutes of lto1 on a small CPU for nothing measurable:
# the time is spent in the static libraries, which are not LTO objects) and no strip.
pybind11_add_module(s2t_python NO_EXTRAS
  src/module.cpp
  src/errors.cpp
  src/arrays.cpp
  src/model.cpp
  src/world.cpp
  src/result.cpp
  src/planner.cpp
  src/render.cpp)
target_link_libraries(s2t_python PRIVATE s2t::planning s2t::guidance s2t::speech)
target_compile_definitions(s2t_python PRIVATE S2T_VERSION="${PROJECT_VERSION}")
target_compile_options(s2t_python PRIVATE -Wall -Wextra)
set_target_properties(s2t_python PROPERTIES
  OUTPUT_NAME s2t
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
install(TARGETS s2t_python LIBRARY DESTINATION ${S2T_PYTHON_INSTALL_DIR})
install(FILES ${PROJECT_SOURCE_DIR}/examples/python/plan_scenarios.py
  DESTINATION ${CMAKE_INSTALL_DATADIR}/s2t/examples/python)
