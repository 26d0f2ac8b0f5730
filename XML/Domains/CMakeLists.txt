# The VTK module SonicVolume::Domains: server-manager domains for the proxies in XML/ (the
# XML names a domain element Foo, ParaView instantiates vtkSMFoo through the client-server
# wrapping, which the plugin gives this module). In every build, server-only too: proxies are
# created wherever the server manager runs (pvpython, pvbatch, the GUI client).
vtk_module_add_module(SonicVolume::Domains
  CLASSES vtkSMSonicSoundMatrixDomain)
