# Deployment checks (issue 13): the installed tree, used with PV_PLUGIN_PATH only, and one
# version number everywhere.
find_program(PVPYTHON_EXECUTABLE pvpython REQUIRED)
find_program(SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
find_program(SONICVOLUME_XVFB Xvfb REQUIRED)

# Installs this build into a temporary prefix (removed afterwards) and runs the README's and
# the package docstring's pvpython examples from there (run_install.py). The examples make a
# legend, which creates a render view: under Xvfb (Debian's VTK needs an X server for views).
add_test(NAME Install.Tree
  COMMAND "${SYSTEM_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/run_install.py"
          "${CMAKE_COMMAND}" "${CMAKE_BINARY_DIR}" "${PROJECT_SOURCE_DIR}"
          "${PVPYTHON_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Testing/run_with_xvfb.sh"
          "${SONICVOLUME_XVFB}" "${CMAKE_CURRENT_BINARY_DIR}/install"
          "${SONICVOLUME_PLUGIN_SUBDIR}")
set_tests_properties(Install.Tree PROPERTIES LABELS "Install" TIMEOUT 600)

add_test(NAME Install.Version
  COMMAND "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/check_version.py"
          "${PROJECT_VERSION}" "${SONICVOLUME_PLUGIN_FILE}" "${PROJECT_SOURCE_DIR}")
set_tests_properties(Install.Version PROPERTIES LABELS "Install" TIMEOUT 120
  ENVIRONMENT "PV_PLUGIN_PATH=;PYTHONPATH=")

# The ParaView and Qt in use, in the test output (`ctest -R Install.ParaViewVersion -V`) and
# checked: pvpython runs the ParaView the plugin was built against, and the plugin links the Qt
# major version of ParaView's own Qt libraries (check_paraview_version.py).
set(_sonic_qt_major)
if (SONICVOLUME_BUILD_GUI)
  set(_sonic_qt_major "${SONICVOLUME_QT_MAJOR_VERSION}")
endif ()
add_test(NAME Install.ParaViewVersion
  COMMAND "${PVPYTHON_EXECUTABLE}" --dr "${CMAKE_CURRENT_SOURCE_DIR}/check_paraview_version.py"
          "${ParaView_VERSION}" "${_sonic_qt_major}" "${SONICVOLUME_PLUGIN_FILE}")
set_tests_properties(Install.ParaViewVersion PROPERTIES LABELS "Install" TIMEOUT 120)

# A ParaView whose CMake config is installed without VTK's (Debian sid's paraview-dev 6.1):
# configuring against it must stop with the project's message naming the missing VTK config,
# not CMake's generic one (ParaViewWithoutVTK/ stands in for sid's config).
add_test(NAME Install.NoVTKConfigMessage
  COMMAND "${CMAKE_COMMAND}" -S "${PROJECT_SOURCE_DIR}" -B "${CMAKE_CURRENT_BINARY_DIR}/no-vtk-config"
          "-DParaView_DIR=${CMAKE_CURRENT_SOURCE_DIR}/ParaViewWithoutVTK")
set_tests_properties(Install.NoVTKConfigMessage PROPERTIES LABELS "Install" TIMEOUT 120
  PASS_REGULAR_EXPRESSION "which[ \n]+it[ \n]+needs,[ \n]+is[ \n]+nowhere")
