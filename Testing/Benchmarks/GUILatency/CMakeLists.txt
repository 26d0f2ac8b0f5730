# The GUI benchmark's latency probe (SonicLatencyProbe.cxx): a shared library that
# bench_gui_latency.py preloads into the real ParaView client. Built with the GUI, never
# installed, not a ParaView plugin (a plugin would be installed beside SonicVolume).
set(CMAKE_AUTOMOC ON)
find_package(Qt${SONICVOLUME_QT_MAJOR_VERSION} REQUIRED COMPONENTS Widgets)
add_library(SonicLatencyProbe SHARED SonicLatencyProbe.cxx SonicLatencyProbe.h)
target_link_libraries(SonicLatencyProbe
  PRIVATE
    ParaView::pqCore
    ParaView::qttesting
    ParaView::RemotingViews
    VTK::RenderingCore
    Qt${SONICVOLUME_QT_MAJOR_VERSION}::Widgets)
