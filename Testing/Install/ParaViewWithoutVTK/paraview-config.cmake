# Test-only stand-in for Debian sid's ParaView 6.1 CMake config (Install.NoVTKConfigMessage):
# like that one it is built against an external VTK and looks for it, and like sid's
# packaging there is no VTK config to find.
set(_paraview_use_external_vtk "ON")
find_package(VTK REQUIRED PATHS "${CMAKE_CURRENT_LIST_DIR}/no-vtk-here" NO_DEFAULT_PATH)
set(ParaView_FOUND TRUE)
