"""One version everywhere: project(VERSION) (passed by CMake) must be the version the plugin
reports to ParaView (paraview_add_plugin VERSION), sonicvolume.__version__ of the package the
plugin embeds and of the source checkout's package, the README's and the CHANGELOG's newest.

Usage: pvpython --dr check_version.py PROJECT_VERSION PLUGIN.so SOURCE_DIR
"""
import importlib.util
import os
import re
import sys

version, plugin, source = sys.argv[1:4]
from paraview import servermanager  # noqa: E402
from paraview.simple import LoadPlugin  # noqa: E402

LoadPlugin(plugin, remote=False)
info = servermanager.vtkSMProxyManager.GetProxyManager().GetPluginManager().GetLocalInformation()
found = {}
found["plugin"] = [info.GetPluginVersion(i) for i in range(info.GetNumberOfPlugins())
                   if info.GetPluginName(i) == "SonicVolume"]
import sonicvolume  # noqa: E402  (served by the plugin)
found["embedded package"] = [sonicvolume.__version__]
package_dir = os.path.join(source, "Plugin", "Python", "sonicvolume")
spec = importlib.util.spec_from_file_location(
    "sonicvolume_checkout", os.path.join(package_dir, "__init__.py"),
    submodule_search_locations=[package_dir])
checkout = importlib.util.module_from_spec(spec)
sys.modules[spec.name] = checkout
spec.loader.exec_module(checkout)
found["checkout package"] = [checkout.__version__]
with open(os.path.join(source, "README.md")) as f:
    found["README"] = re.findall(r"^Version ([0-9][0-9.]*)", f.read(), re.M)
with open(os.path.join(source, "CHANGELOG.md")) as f:
    found["CHANGELOG"] = re.findall(r"^## ([0-9][0-9.]*)", f.read(), re.M)[:1]

failures = 0
for where, values in found.items():
    ok = values == [version]
    failures += not ok
    print("%-17s %s %s" % (where, values, "ok" if ok else "FAIL: project(VERSION) is " + version))
sys.exit(1 if failures else 0)
